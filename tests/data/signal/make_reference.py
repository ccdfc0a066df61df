#!/usr/bin/python3
"""Reference vectors for tests/signal, made with scipy (Debian's python3-scipy).

Run: /usr/bin/python3 tests/data/signal/make_reference.py   (writes the CSV files beside it)
Every number is written with 17 significant digits, so it reads back bit for bit.
"""
import os
import numpy as np
import scipy
from scipy import signal

here = os.path.dirname(os.path.abspath(__file__))
fmt = "%.17g"


def save(name, header, columns):
    rows = np.column_stack(columns)
    np.savetxt(os.path.join(here, name), rows, delimiter=",", header=",".join(header),
               comments="", fmt=fmt)


# Butterworth designs: type (0 low, 1 high, 2 band), order, edges (relative to Nyquist),
# coefficient count, then b and a padded with zeros to 17 entries
designs = [(0, 1, 0.3), (0, 2, 0.1), (0, 4, 8 / 175), (0, 4, 10 / 175), (0, 4, 0.5),
           (0, 6, 0.25), (0, 8, 0.6), (0, 3, 0.02), (1, 1, 0.4), (1, 2, 0.2),
           (1, 4, 20 / 1000), (1, 5, 0.7), (2, 1, 0.1, 0.4), (2, 2, 0.2, 0.5),
           (2, 4, 20 / 1000, 450 / 1000), (2, 8, 0.3, 0.45)]
rows = []
for d in designs:
    kind, order, edges = d[0], d[1], list(d[2:])
    btype = ["lowpass", "highpass", "bandpass"][kind]
    b, a = signal.butter(order, edges if kind == 2 else edges[0], btype=btype)
    pad = lambda v: np.concatenate([v, np.zeros(17 - len(v))])
    rows.append(np.concatenate([[kind, order, edges[0], edges[1] if kind == 2 else 0, len(b)],
                                pad(b), pad(a)]))
rows = np.array(rows)
save("butter.csv", ["type", "order", "w1", "w2", "n"] + ["b%d" % i for i in range(17)] +
     ["a%d" % i for i in range(17)], [rows[:, i] for i in range(rows.shape[1])])

# filtfilt: a noisy signal with a trend, through several designs; MATLAB's padding
# (3 * (max(len(a), len(b)) - 1)) and scipy's default (3 * max(len(a), len(b)))
rng = np.random.default_rng(6)
n = 600
t = np.arange(n) / 350.0
x = 0.3 + 2 * np.sin(2 * np.pi * 1.3 * t) + 0.5 * rng.standard_normal(n) + 0.8 * t
cases = {"lp4": signal.butter(4, 8 / 175), "lp2": signal.butter(2, 0.3),
         "hp4": signal.butter(4, 0.05, "highpass"), "bp2": signal.butter(2, [0.1, 0.3], "bandpass"),
         "lp8": signal.butter(8, 0.2)}
names, cols = ["x"], [x]
for key, (b, a) in cases.items():
    nfilt = max(len(a), len(b))
    names += [key + "_matlab", key + "_scipy"]
    cols += [signal.filtfilt(b, a, x, padtype="odd", padlen=3 * (nfilt - 1)),
             signal.filtfilt(b, a, x)]
    names.append(key + "_zi")
    zi = signal.lfilter_zi(b, a)
    cols.append(np.concatenate([zi, np.zeros(n - len(zi))]))
save("filtfilt.csv", names, cols)

# resample_poly: 2000 Hz EMG-like noise to 350 Hz (7/40), and two other ratios
x = rng.standard_normal(2001) * np.sin(np.linspace(0, 3, 2001)) + 0.1
save("resample_in.csv", ["x"], [x])
save("resample_7_40.csv", ["y"], [signal.resample_poly(x, 7, 40)])
save("resample_3_2.csv", ["y"], [signal.resample_poly(x[:301], 3, 2)])
save("resample_350_155.csv", ["y"], [signal.resample_poly(x[:500], 350, 155)])

# find_peaks with distance and prominence on a noisy signal
tp = np.arange(1500) / 350.0
xp = np.cos(2 * np.pi * tp / 0.9) + 0.15 * rng.standard_normal(1500)
peaks, _ = signal.find_peaks(xp, distance=100, prominence=0.8)
save("peaks_x.csv", ["x"], [xp])
save("peaks_idx.csv", ["index"], [peaks.astype(float)])

with open(os.path.join(here, "VERSIONS"), "w") as f:
    f.write("scipy %s numpy %s\n" % (scipy.__version__, np.__version__))
