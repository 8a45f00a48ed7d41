# What the AIBO-like dog's events sound like: the audio track of video.mp4 is mixed from these,
# and the live page may play the same files. Format: models/aibo/README.md, "Sounds".
# The files are made by tools/make_dog_sounds.py (mono, 16-bit WAV at sample_rate_hz).
sample_rate_hz: 22050
# events.csv's `sound` rows (fired by a motions.yaml keyframe's `sound:`, each time the keyframe
# is passed, so a looping sequence repeats its sound every lap): the row's detail names the
# sound; it plays offset_s after the row's time (negative: before), at gain (1 = as recorded)
sounds:
  bark: {file: bark.wav, offset_s: -0.05, gain: 1.0}      # sit_bark: just before the mouth is widest
  growl: {file: growl.wav, offset_s: 0.0, gain: 0.9}      # lie_growl: while the mouth is half open
  breathe: {file: breathe.wav, offset_s: 0.0, gain: 0.8}  # stand_wag_breathe: one breath a lap, rising then sinking
# the actor's `say` rows: the detail is the text, spoken by espeak-ng into the file named here
# (tools/make_dog_sounds.py); a text not listed plays nothing and warns in events.csv
speech:
  voice: en
  gain: 1.0
  texts:
    good dog: say_good_dog.wav
    bad dog: say_bad_dog.wav
