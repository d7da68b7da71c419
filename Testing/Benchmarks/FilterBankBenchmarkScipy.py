"""scipy.ndimage's side of FilterBankBenchmark: the same 50 features on the same volume, with the
reference pipeline's definitions (mode 'reflect', truncate 4; DoG = G(s) - G(0.66 s); structure
tensor from gradients at s, products smoothed at 2 s; Hessian from order-2 and mixed 1,1 filters
at s; eigenvalues ascending as numpy.linalg.eigvalsh gives them), timed in this process, then
compared with SparseVR's exported features: per family the largest |SparseVR - scipy| relative to
the scipy feature's value range (max - min), over all scales, and where it occurs.

    /usr/bin/python3 FilterBankBenchmarkScipy.py DIR N SPARSEVR_SECONDS SPARSEVR_ONE_THREAD_SECONDS

DIR holds volume.f32 (N^3 float32, x fastest), features.f32 (the features one after another) and
names.txt. When VIGRA (python3-vigra, the library ilastik is built on) is importable, its time
for the same families (one thread) is printed too, with how far its values are from scipy's.
"""

import os
import sys
import time

import numpy as np
from scipy import ndimage as ndi

SCALES = (0.7, 1.0, 1.6, 3.5, 5.0)
FAMILIES = ("Gaussian", "LaplacianOfGaussian", "GradientMagnitude", "DifferenceOfGaussians",
            "StructureTensorEigenvalues", "HessianEigenvalues")


def scale_name(s):
    return ("%.3f" % s).rstrip("0").rstrip(".")


def eigenvalues(m):
    return np.moveaxis(np.linalg.eigvalsh(np.moveaxis(m, (0, 1), (-2, -1))), -1, 0)


def scipy_features(v):
    f = {}
    for s in SCALES:
        n = scale_name(s)
        g = ndi.gaussian_filter(v, s)
        f["FB_Gaussian_" + n] = g
        f["FB_LaplacianOfGaussian_" + n] = ndi.gaussian_laplace(v, s)
        f["FB_GradientMagnitude_" + n] = ndi.gaussian_gradient_magnitude(v, s)
        f["FB_DifferenceOfGaussians_" + n] = g - ndi.gaussian_filter(v, 0.66 * s)
        grads = [ndi.gaussian_filter(v, s, order=o) for o in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
        st = np.empty((3, 3) + v.shape, np.float32)
        hs = np.empty((3, 3) + v.shape, np.float32)
        for i in range(3):
            for j in range(i, 3):
                st[i, j] = st[j, i] = ndi.gaussian_filter(grads[i] * grads[j], 2 * s)
                o = [0, 0, 0]
                o[i] += 1
                o[j] += 1
                hs[i, j] = hs[j, i] = ndi.gaussian_filter(v, s, order=o)
        for family, tensor in (("StructureTensorEigenvalues", st), ("HessianEigenvalues", hs)):
            for k, e in enumerate(eigenvalues(tensor)):
                f["FB_%s_%s_%d" % (family, n, k)] = e
    return f


def vigra_features(vigra, v):
    f = {}
    for s in SCALES:
        n = scale_name(s)
        g = np.asarray(vigra.filters.gaussianSmoothing(v, s))
        f["FB_Gaussian_" + n] = g
        f["FB_LaplacianOfGaussian_" + n] = np.asarray(vigra.filters.laplacianOfGaussian(v, s))
        f["FB_GradientMagnitude_" + n] = np.asarray(vigra.filters.gaussianGradientMagnitude(v, s))
        f["FB_DifferenceOfGaussians_" + n] = g - np.asarray(vigra.filters.gaussianSmoothing(v, 0.66 * s))
        st = np.asarray(vigra.filters.structureTensorEigenvalues(v, s, 2 * s))
        hs = np.asarray(vigra.filters.hessianOfGaussianEigenvalues(v, s))
        for family, e in (("StructureTensorEigenvalues", st), ("HessianEigenvalues", hs)):
            for k in range(3):  # VIGRA sorts descending
                f["FB_%s_%s_%d" % (family, n, k)] = e[..., 2 - k]
    return f


def compare(label, mine, reference, names, n):
    print("  %-28s %-12s %-8s %s" % ("family", label, "at scale", "where"))
    border = np.zeros((n, n, n), bool)
    b = 20  # the largest Gaussian radius of the default set
    border[:b] = border[-b:] = True
    border[:, :b] = border[:, -b:] = True
    border[:, :, :b] = border[:, :, -b:] = True
    for family in FAMILIES:
        worst, at, where = 0.0, "", ""
        for name in names:
            if not name.startswith("FB_" + family + "_"):
                continue
            a, r = mine[name], reference[name]
            span = float(r.max() - r.min()) or 1.0
            d = np.abs(a.astype(np.float64) - r.astype(np.float64)) / span
            if d.max() >= worst:
                worst, at = float(d.max()), name[len("FB_" + family + "_"):]
                i = np.unravel_index(np.argmax(d), d.shape)
                where = "border" if border[i] else "interior"
                where += ", interior max %.1e" % d[~border].max()
        print("  %-28s %-12.2e %-8s %s" % (family, worst, at, where))


def main():
    folder, n = sys.argv[1], int(sys.argv[2])
    sparsevr_all, sparsevr_one = float(sys.argv[3]), float(sys.argv[4])
    names = open(os.path.join(folder, "names.txt")).read().split()
    v = np.fromfile(os.path.join(folder, "volume.f32"), dtype=np.float32).reshape(n, n, n)
    raw = np.fromfile(os.path.join(folder, "features.f32"), dtype=np.float32).reshape(len(names), n, n, n)
    mine = {name: raw[i] for i, name in enumerate(names)}

    t0 = time.perf_counter()
    reference = scipy_features(v)
    seconds = time.perf_counter() - t0
    missing = [name for name in names if name not in reference]
    if missing:
        print("  names differ from scipy's: %s" % missing[:5])
        sys.exit(1)
    print("  scipy.ndimage %s (1 thread): %.2f s; SparseVR %.3f s: %.1fx faster (%.1fx on 1 thread)"
          % (__import__("scipy").__version__, seconds, sparsevr_all, seconds / sparsevr_all, seconds / sparsevr_one))
    compare("max rel diff", mine, reference, names, n)

    try:
        import vigra
    except ImportError:
        print("  VIGRA: not importable (python3-vigra), skipped")
        return
    vv = vigra.taggedView(v, "zyx")
    t0 = time.perf_counter()
    other = vigra_features(vigra, vv)
    seconds = time.perf_counter() - t0
    print("  VIGRA %s: %.2f s; SparseVR %.1fx faster. VIGRA against scipy (other kernels and borders, below):"
          % (vigra.version, seconds, seconds / sparsevr_all))
    compare("rel diff", other, reference, names, n)


if __name__ == "__main__":
    main()
