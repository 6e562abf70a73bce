# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# saccade configuration: every key at its default (docs/configuration.md explains each one).
# A key left out keeps its default; an unknown key or a value out of range is an error.

model: itti                  # itti (saliency and surprise) or goncalves (the multi-resolution fovea)

goncalves:                   # model goncalves only
  levels: 4                  # fovea levels: 0 the whole image … 3 an unsampled 16 × 16 window
  size: 16                   # cells a level side
  sigma: 1.0                 # Gaussian-derivative kernels, in cells; radius ceil(4σ)
  disparity_range: 2         # stereo disparity D: largest shift sought, in cells of level 0
  disparity_patch: 1         # radius of the compared patch of I^(2), in cells of a level
  profile: monitor           # the task profile of S when the caller gives no weights
  profiles:                  # w of S = Σ w·map (Gonçalves eq. 7, Fig. 5)
    monitor: {D: 1, I0: 1, I1: 1, I2: 1, M: 1, E: 3, P: 0, T: 1, H: 0}
    search:  {D: 1, I0: 1, I1: 1, I2: 1, M: 1, E: 0, P: 0, T: 3, H: 0}
    reach:   {D: 1, I0: 1, I1: 1, I2: 1, M: 1, E: 3, P: 3, T: 0, H: 3}
    avoid:   {D: 3, I0: 1, I1: 1, I2: 1, M: 3, E: 0, P: 1, T: 0, H: 1}

channels:
  intensity_threshold: 0.1   # colour only where I > 0.1 · max(I)

feature_maps:
  centers: [2, 3, 4]         # center levels c
  deltas: [3, 4]             # surround levels s = c + δ
  map_level: 4               # level of the conspicuity, saliency and surprise maps
  adapt: true                # frames under 256 pixels a side: centers and map_level an octave lower per halving

gabor:
  orientations: 4            # θ = 0°, 45°, 90°, 135°
  size: 9                    # kernel side, pixels of the pyramid level (odd)
  sigma: 2.0                 # Gaussian envelope, pixels
  wavelength: 6.0            # carrier period, pixels

normalize:
  method: maxima             # maxima (Itti, Koch & Niebur 1998) | iterative (Itti & Koch 2001)
  ceiling: 1.0               # N(·) scales every map to [0, ceiling] (Itti's M)
  local_max_threshold: 0.1   # local maxima below 0.1 · M do not count in m̄
  flat_range: 0.00001        # a map with max − min below this is flat: N(·) gives 0
  iterations: 5              # iterative: the iterations of the competition
  sigma_ex: 0.02             # iterative: excitatory σ, a fraction of the map's longer side
  sigma_inh: 0.25            # iterative: inhibitory σ, likewise
  c_ex: 0.5                  # iterative: excitation's strength (the DoG's c_ex² · G_ex)
  c_inh: 1.5                 # iterative: inhibition's strength (c_inh² · G_inh)
  C_inh: 0.02                # iterative: global inhibition, a fraction of the map's maximum

saliency:
  blur: 0.03                 # σ of S's Gaussian blur, a fraction of the map's width

weights:                     # S = Σ w_f N(F̄_f) / Σ w_f: the top-down bias
  intensity: 1.0
  color: 1.0
  orientation: 1.0

surprise:
  A: 1.0                     # initial shape α
  B: 3.3333333               # initial inverse scale β: 1/(1 − ξ); leave out to derive it from xi
  xi: 0.7                    # forgetting factor ξ
  formula: exact             # exact | as_printed
  memory: accumulate         # accumulate | paper

fixations:
  ior_radius: 0.16666667     # inhibition of return: 1/6 of min(width, height)
