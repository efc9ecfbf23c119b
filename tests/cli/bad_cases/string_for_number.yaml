# expect: 4:11: crash.pulse.peak: 'lots': expected a number
crash:
  pulse:
    peak: lots
