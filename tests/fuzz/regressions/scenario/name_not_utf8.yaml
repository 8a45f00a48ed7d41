name: badÿþname
duration_s: 1
