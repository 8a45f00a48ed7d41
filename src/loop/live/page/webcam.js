// The page's webcam as a robot's camera: for each camera the run takes from a browser, a button
// that asks for this computer's camera (getUserMedia), then sends its frames at the robot
// camera's rate, scaled and centre-cropped to its size, as JPEG files. One frame is in flight at
// a time, so a slow link drops frames here rather than queueing them up (a queued frame is an
// old one). Each frame carries the time the browser stamped it with (the video's media time),
// which the run writes beside the first frame it reads: the page's own timing, on the trial's clock.
'use strict';

class Webcam {
  constructor(cam, api, box) {
    this.cam = cam;
    this.api = api;
    this.sent = 0; this.accepted = 0; this.dropped = 0; this.refused = 0;
    this.inFlight = false;
    this.nextDueS = -Infinity;
    const fig = document.createElement('figure');
    this.button = document.createElement('button');
    this.button.type = 'button';
    this.button.id = `webcam-${cam.name}`;
    this.button.textContent = `Use my camera as “${cam.name}”`;
    this.button.onclick = () => this.start();
    this.video = document.createElement('video');
    this.video.muted = true;
    this.video.playsInline = true;
    this.video.hidden = true;
    this.canvas = document.createElement('canvas');
    this.canvas.width = cam.width;
    this.canvas.height = cam.height;
    this.canvas.className = 'webcam-preview';
    this.status = document.createElement('figcaption');
    this.status.id = `webcam-status-${cam.name}`;
    this.status.textContent = `${cam.name}: ${cam.width}×${cam.height} at ${cam.rate_hz} Hz, waiting for your camera`;
    fig.append(this.button, this.video, this.canvas, this.status);
    box.append(fig);
  }

  async start() {
    this.button.disabled = true;
    try {
      this.stream = await navigator.mediaDevices.getUserMedia({ video: { width: { ideal: 640 }, height: { ideal: 480 } }, audio: false });
    } catch (e) {
      this.button.disabled = false;
      this.status.textContent = `${this.cam.name}: no camera (${e.name}: ${e.message})`;
      return;
    }
    this.video.srcObject = this.stream;
    await this.video.play();
    this.button.textContent = `Sending to “${this.cam.name}”`;
    // the camera's own capture time where the browser has it, on the wall clock the run reads too
    const onFrame = (now, meta) => {
      this.frame(meta.mediaTime, performance.timeOrigin + (meta.captureTime ?? now));
      this.video.requestVideoFrameCallback(onFrame);
    };
    if ('requestVideoFrameCallback' in this.video) this.video.requestVideoFrameCallback(onFrame);
    else setInterval(() => this.frame(this.video.currentTime, Date.now()), 1000 / (2 * this.cam.rate_hz));
  }

  // a new video frame: sent when the robot camera's period is up and none is in flight
  frame(mediaS, capturedMs) {
    // on a grid of the robot camera's period, a quarter period early at most, so that a video
    // whose frames jitter keeps the rate; after a stall the grid starts afresh
    const period = 1 / this.cam.rate_hz;
    if (this.inFlight || mediaS < this.nextDueS - period / 4) return;
    const v = this.video, w = this.cam.width, h = this.cam.height;
    if (!v.videoWidth) return;
    this.nextDueS = mediaS - this.nextDueS > period ? mediaS + period : this.nextDueS + period;
    // the largest centred part of the video with the robot camera's shape
    const scale = Math.min(v.videoWidth / w, v.videoHeight / h);
    const sw = w * scale, sh = h * scale;
    this.canvas.getContext('2d').drawImage(v, (v.videoWidth - sw) / 2, (v.videoHeight - sh) / 2, sw, sh, 0, 0, w, h);
    this.inFlight = true;
    this.canvas.toBlob((blob) => this.send(blob, mediaS, capturedMs), 'image/jpeg', 0.85);
  }

  async send(blob, mediaS, capturedMs) {
    try {
      const r = await fetch(this.api(`camera/${encodeURIComponent(this.cam.name)}?t=${mediaS.toFixed(4)}&captured=${capturedMs.toFixed(1)}`),
        { method: 'POST', body: blob, headers: { 'Content-Type': 'image/jpeg' } });
      this.sent++;
      if (r.status === 200) this.accepted++;
      else if (r.status === 409) this.refused++;
      else this.dropped++;
    } catch (e) {
      this.dropped++;
    }
    this.inFlight = false;
    const busy = this.refused ? `, ${this.refused} refused: another page drives this camera` : '';
    this.status.textContent = `${this.cam.name}: ${this.sent} frames sent, ${this.accepted} taken, ${this.dropped} dropped${busy}`;
    this.status.dataset.accepted = this.accepted;
  }
}

function setUpWebcams(info, api) {
  const cams = info.browser_cameras || [];
  if (!cams.length) return;
  const box = document.getElementById('webcams');
  box.hidden = false;
  for (const cam of cams) new Webcam(cam, api, box.querySelector('div'));
}
