#!/usr/bin/python3
"""Synthesises the AIBO-like dog's sounds and the actor's spoken texts into models/aibo/sounds/.

The dog's sounds are made with SoX from noise and oscillators, shaped by envelopes and filters
(no recordings, so they can be remade and changed here); the actor's texts are spoken by
espeak-ng. models/aibo/sounds/sounds.yaml says which event plays which file: this script makes
every file it names, the dog's from the recipes below and the texts under `speech:` with
espeak-ng, and warns about a `{do: say, text: ...}` in scenes/*.yaml that sounds.yaml does not
list. All files are mono 16-bit WAV at sounds.yaml's sample_rate_hz; SoX runs with a fixed
random seed and without dither, so running the script again gives identical files.

    tools/make_dog_sounds.py            # (re)make every file
    tools/make_dog_sounds.py --play bark  # and play one with SoX's `play`
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOUNDS = ROOT / "models" / "aibo" / "sounds"

# Each recipe is a list of SoX effect chains, one per part, concatenated in order. A part is the
# arguments after `sox -n <part.wav>`: a `synth` source and the effects that shape it.
RECIPES = {
    # a short "woof": a falling sawtooth (the voice, 560 -> 330 Hz) with pink noise (the breath
    # through the open mouth), band-passed around the chest and mouth resonance, driven into
    # overdrive for roughness; 4 ms attack, the sound dying away over 0.25 s
    "bark": [
        "synth 0.28 sawtooth 560-330 synth 0.28 pinknoise mix "
        "bandpass 850 1.2q overdrive 12 gain -6 highpass 180 fade p 0.004 0.28 0.22 gain -n -1",
    ],
    # a low rumble: a sawtooth at 95-110 Hz amplitude-modulated at 26 Hz (the rattle of a growl),
    # with brown noise, low-passed; it swells over 0.15 s, holds while the mouth is open and fades
    "growl": [
        "synth 0.95 sawtooth 100-92 synth 0.95 sine amod 26 70 synth 0.95 brownnoise mix "
        "lowpass 700 overdrive 8 tremolo 7 25 fade h 0.15 0.95 0.3 gain -n -3",
    ],
    # one breath: pink noise band-passed high and quiet for the inhale (0.6 s), a short pause,
    # then lower and louder for the exhale (0.85 s), each with a soft swell and fade
    "breathe": [
        "synth 0.6 pinknoise bandpass 1900 0.7q fade h 0.25 0.6 0.3 gain -n -14",
        "synth 0.15 sine 0 gain -100",
        "synth 0.85 pinknoise bandpass 1100 0.8q fade h 0.12 0.85 0.55 gain -n -9",
    ],
}


def sox(*args):
    subprocess.run(["sox", "-R", "-D", *args], check=True)


def make_recipe(name, parts, rate, out):
    with tempfile.TemporaryDirectory() as tmp:
        files = []
        for i, chain in enumerate(parts):
            f = os.path.join(tmp, f"{i}.wav")
            sox("-n", "-r", str(rate), "-c", "1", "-b", "16", f, *chain.split())
            files.append(f)
        sox(*files, "-r", str(rate), "-c", "1", "-b", "16", str(out))


def make_speech(text, voice, rate, out):
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "raw.wav")
        subprocess.run(["espeak-ng", "-v", voice, "-s", "150", "-w", raw, text], check=True)
        # leading and trailing silence cut, so the words start at the event's time
        sox(raw, "-r", str(rate), "-c", "1", "-b", "16", str(out),
            "silence", "1", "0.005", "0.3%", "reverse", "silence", "1", "0.005", "0.3%", "reverse", "gain", "-n", "-2")


def scene_texts():
    """The texts of every `say` in the shipped scenes' actor scripts."""
    texts = set()
    for scene in sorted((ROOT / "scenes").glob("*.yaml")):
        doc = yaml.safe_load(scene.read_text())
        for obj in ((doc or {}).get("world") or {}).get("objects") or []:
            for action in obj.get("script") or []:
                if action.get("do") == "say":
                    texts.add(str(action.get("text", "good dog")))
    return texts


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--play", metavar="NAME", help="play this sound (a name under sounds:) when done")
    args = ap.parse_args()
    bank = yaml.safe_load((SOUNDS / "sounds.yaml").read_text())
    rate = int(bank["sample_rate_hz"])
    for name, entry in bank["sounds"].items():
        if name not in RECIPES:
            sys.exit(f"sounds.yaml names sound '{name}', which has no recipe in {__file__}")
        make_recipe(name, RECIPES[name], rate, SOUNDS / entry["file"])
    speech = bank.get("speech") or {}
    for text, file in (speech.get("texts") or {}).items():
        make_speech(str(text), speech.get("voice", "en"), rate, SOUNDS / file)
    for text in sorted(scene_texts() - set(map(str, (speech.get("texts") or {}).keys()))):
        print(f"warning: a scene says '{text}', which sounds.yaml's speech.texts does not list: it will be silent", file=sys.stderr)
    for f in sorted(SOUNDS.glob("*.wav")):
        print(f"{f.relative_to(ROOT)}: {f.stat().st_size} bytes")
    if args.play:
        subprocess.run(["play", "-q", str(SOUNDS / bank["sounds"][args.play]["file"])], check=False)


if __name__ == "__main__":
    main()
