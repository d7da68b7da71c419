"""What the volume benchmarks share: their command line (plugin, size, scene, noise), the
process's peak RSS and the Dice of each class. Imports neither ParaView nor VTK, so that the
scikit-learn side (plain python3) uses it too."""

import argparse
import resource

import numpy as np


def volume_arguments(doc):
    """A parser with --plugin, --size (n or nx x ny x nz), --scene and --noise; add more, then parse."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--size", default="512", help="n (an n^3 cube) or nx x ny x nz, e.g. 1024x1024x256")
    parser.add_argument("--scene", default="BallsAndRods")
    parser.add_argument("--noise", type=float, default=0.3)
    return parser


def dimensions(size):
    """[nx, ny, nz] of a --size value."""
    return [int(v) for v in size.split("x")] if "x" in size else [int(size)] * 3


def peak_rss_gib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0 ** 2  # KiB on Linux


def dice_per_class(predicted, truth, background):
    """Dice of every class of `truth` but `background`, in increasing class order."""
    dice = []
    for c in np.unique(truth):
        if c == background:
            continue
        a, b = predicted == c, truth == c
        dice.append(2.0 * np.sum(a & b) / max(1, np.sum(a) + np.sum(b)))
    return dice
