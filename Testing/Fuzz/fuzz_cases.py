"""Random cases for the fuzz harness: plain data (JSON-able dicts) drawn from a seeded random
generator, so that a case number and the seed reproduce a case exactly. `generate` runs in the
driver (any Python 3); the array and dictionary builders run in the pvbatch worker (numpy)."""

import random

SIZES = [1, 1, 2, 3, 4, 5, 7, 8, 12, 16, 20, 24, 31, 32, 40, 48]
DTYPES = ["uint8", "int16", "uint16", "int32", "float32", "float64"]
KINDS = [("scene", 8), ("seeds_from_labels", 11), ("scribble", 10), ("intensity", 15), ("csc", 14),
         ("forest", 15), ("apply", 9), ("accuracy", 9), ("render", 9)]


def is_answer_name(name):
    """Mirror of sparsevr::isAnswerArrayName (Filters/Kernels/common/ArrayRoles.h)."""
    n = (name or "").lower()
    return ("label" in n or "seed" in n or "scribble" in n or "truth" in n or n.startswith("probability")
            or n in ("uncertainty", "confidence") or n.startswith("vtk"))


def pick(r, values):
    return values[r.randrange(len(values))]


def dims(r, small=False):
    top = SIZES[:12] if small else SIZES
    d = [pick(r, top) for _ in range(3)]
    if r.random() < 0.15:
        d[2] = 1  # one slice: 2D paths
    return d


def intensity_array(r, name, cell=False):
    dtype = pick(r, DTYPES)
    a = {"name": name, "dtype": dtype, "pattern": pick(r, ["noise", "shapes", "shapes", "constant", "ramp"]),
         "seed": r.randrange(1 << 30), "components": 1, "cell": cell}
    if dtype.startswith("float") and r.random() < 0.15:
        a["nan"] = pick(r, [1e-3, 0.01, 0.2])
    if dtype.startswith("float") and r.random() < 0.1:
        a["inf"] = pick(r, [1e-3, 0.05])
    if r.random() < 0.2:
        a["const_region"] = True
    return a


def label_array(r, name, lo=None, hi=None):
    lo = pick(r, [0, 0, 1, -2]) if lo is None else lo
    hi = pick(r, [1, 2, 3, 3, 4, 6, 300]) if hi is None else hi
    dtype = pick(r, ["int32", "int32", "uint8", "int16", "float32", "float64"])
    return {"name": name, "dtype": dtype, "pattern": "labels", "seed": r.randrange(1 << 30), "components": 1,
            "label_range": [lo, max(lo, hi)], "fractional": dtype.startswith("float") and r.random() < 0.1,
            "missing": r.random() < 0.2, "cell": False}


def volume(r, small=False, intensity_name=None):
    """A volume: an intensity (under a random name), usually a TrueLabel, and decoys."""
    spec = {"dims": dims(r, small), "arrays": []}
    if r.random() < 0.1:
        spec["spacing"] = [pick(r, [1.0, 0.5, 2.0, 1e-6, 1e6]) for _ in range(3)]
    if r.random() < 0.1:
        spec["origin"] = [pick(r, [0.0, -10.0, 1e5]) for _ in range(3)]
    name = intensity_name or pick(r, ["Intensity", "Intensity", "ImageScalars", "Density"])
    layout = r.random()
    if layout < 0.75:
        spec["arrays"].append(intensity_array(r, name))
    elif layout < 0.85:
        a = intensity_array(r, name)
        a["components"] = pick(r, [2, 3])
        spec["arrays"].append(a)
    elif layout < 0.95:
        spec["arrays"].append(intensity_array(r, name, cell=True))
    if r.random() < 0.8:
        # distinctive values: a feature computed from it is told apart from the intensity
        spec["arrays"].append(label_array(r, "TrueLabel", 1, pick(r, [2, 3, 5, 300])))
    if r.random() < 0.2:
        spec["arrays"].append(label_array(r, "Label"))
    if r.random() < 0.15:
        spec["arrays"].append(intensity_array(r, "Other"))
    spec["active"] = pick(r, [None, None, name, "TrueLabel", "Label"])
    if spec["active"] and not any(a["name"] == spec["active"] and not a.get("cell") for a in spec["arrays"]):
        spec["active"] = None
    if r.random() < 0.5:
        count = pick(r, [0, 1, 2, 3, 3, 4])
        spec["label_names"] = [pick(r, ["background", "a", "b", "same", "same", "", " ", "x y", "other"])
                               for _ in range(count)]
    return spec, name


def array_choice(r, data_name):
    return pick(r, [None, None, data_name, data_name, "TrueLabel", "Label", "Nope", "", "Other"])


def numeric(r, values):
    return pick(r, values)


def choose(r, valid, bad, hostile):
    """A value of the property's domain, or in a hostile case also one outside it."""
    return pick(r, valid + bad) if hostile else pick(r, valid)


def csc_props(r, data_name, hostile):
    p = {}
    choice = array_choice(r, data_name) if hostile else pick(r, [None, data_name])
    if choice is not None:
        p["Scalars"] = choice
    if r.random() < 0.12:
        p["Auto"] = 1
    levels = choose(r, [1, 1, 1, 2, 2, 3], [-1, 0], hostile)
    p["Levels"] = levels
    n = levels if (r.random() < 0.85 or not hostile) else pick(r, [0, 1, 2, 4])
    p["FilterSizes"] = [choose(r, [1, 2, 3, 5, 5, 7, 9, 15], [-1, 0, 33], hostile) for _ in range(max(0, n))]
    p["AtomsPerLevel"] = choose(r, [1, 2, 4, 4, 6, 8, 12], [-1, 0, 30, 200], hostile)
    p["Lambda"] = choose(r, [1e-3, 0.3, 1.0, 1.0, 5.0], [-1.0, 0.0, 1e6, float("nan")], hostile)
    p["Rho"] = choose(r, [0.0, 0.0, 0.5, 10.0], [-1.0, float("inf")], hostile)
    p["Relaxation"] = choose(r, [1.0, 1.8, 1.8], [-1.0, 0.0, 2.0], hostile)
    p["LearningIterations"] = choose(r, [0, 1, 2, 3], [-1], hostile)
    p["CodingIterations"] = choose(r, [1, 2, 3], [0, -2], hostile)
    p["Tolerance"] = choose(r, [0.0, 0.01, 1.0], [-1.0, float("nan")], hostile)
    p["BlackoutFraction"] = choose(r, [0.0, 0.125, 0.95], [-0.5, 1.0], hostile)
    p["Boundary"] = choose(r, ["Circular", "Circular", "Padded", 0, 1], [2, -1], hostile)
    p["Normalize"] = choose(r, [0, 1, 1, 1], [], hostile)
    p["Hierarchical"] = choose(r, [0, 1], [], hostile)
    p["AppendPosition"] = choose(r, [0, 1], [], hostile)
    p["RandomSeed"] = choose(r, [0, 1, 2147483647], [-7], hostile)
    p["LearningVoxels"] = choose(r, [4096, 262144], [-5, 0], hostile)
    return p


def dictionary_spec(r):
    return {"kind": pick(r, ["valid", "valid", "nan", "wrong_tuples", "no_atoms", "extra_poly", "empty", "single",
                             "big_atoms", "file_ascii", "file_truncated", "file_garbled"]),
            "levels": pick(r, [1, 1, 2]), "atoms": pick(r, [2, 4]), "size": pick(r, [3, 5, 7, 21]),
            "seed": r.randrange(1 << 30)}


def seeds_volume(r, grid, hostile):
    spec = {"dims": list(grid["dims"]), "arrays": []}
    for key in ("spacing", "origin"):
        if key in grid:
            spec[key] = list(grid[key])
    if hostile and r.random() < 0.2:
        spec["dims"] = dims(r)  # another grid
    if hostile and r.random() < 0.1:
        spec["spacing"] = [2.0, 1.0, 1.0]
    name = choose(r, ["Seeds"], ["Strokes"], hostile)
    a = label_array(r, name, choose(r, [0], [-2], hostile), choose(r, [2, 2, 3, 4], [1, 300], hostile))
    a["sparse"] = choose(r, [0.05, 0.1, 0.5, 1.0], [0.0, 0.001], hostile)
    spec["arrays"].append(a)
    if r.random() < 0.3:
        spec["label_names"] = [pick(r, ["bg", "same", "same", "", "a"]) for _ in range(pick(r, [1, 2, 3]))]
    return spec


def forest_props(r, hostile):
    p = {}
    p["NumberOfTrees"] = choose(r, [0, 1, 3, 5, 10], [-5], hostile)
    p["MaxDepth"] = choose(r, [0, 1, 3, 16], [-1], hostile)
    p["MinSamplesLeaf"] = choose(r, [1, 1, 2, 5], [-1, 0, 100000], hostile)
    p["FeaturesPerSplit"] = choose(r, [0, 0, 1, 3, -1], [-2, 100], hostile)
    p["BalanceClasses"] = choose(r, [0, 1], [], hostile)
    p["RandomSeed"] = choose(r, [0, 3], [-1], hostile)
    if hostile and r.random() < 0.3:
        p["SeedArray"] = pick(r, ["Seeds", "Strokes", "Nope", "Intensity", ""])
    if hostile and r.random() < 0.3:
        p["FeatureArrays"] = pick(r, [["TrueLabel"], ["Nope"], ["Tzeng11_Intensity"], ["Position_X", "Label"]])
    return p


def generate(seed, index):
    """Case `index` of the run with `seed`."""
    r = random.Random(seed * 1000003 + index)
    total = sum(w for _, w in KINDS)
    x = r.uniform(0, total)
    kind = KINDS[-1][0]
    for k, w in KINDS:
        if x < w:
            kind = k
            break
        x -= w
    hostile = r.random() < 0.4
    case = {"id": index, "seed": seed, "kind": kind, "hostile": hostile}
    if kind == "scene":
        d = [pick(r, SIZES) for _ in range(3)]
        if hostile and r.random() < 0.5:
            d = pick(r, [[0, 8, 8], [-3, 4, 4], [4097, 1, 1], [4096, 4096, 4096], [4000, 4000, 4000],
                         [3000, 3000, 3000], [2000, 2000, 2000]])
        case["props"] = {"Scene": pick(r, [0, 1, 2, 3, 4]), "Dimensions": d,
                         "NoiseLevel": choose(r, [0.0, 0.25, 2.0, 5.0], [-1.0, float("nan"), float("inf")], hostile),
                         "RandomSeed": pick(r, [0, 1, -5]),
                         "Spacing": choose(r, [[1, 1, 1], [1e-12, 1, 1], [2, 0.5, 3]], [[0, 1, 1], [-1, 1, 1]], hostile)}
        if hostile and r.random() < 0.3:
            case["props"]["Scene"] = pick(r, [-1, 5, 99])
        return case
    small = kind in ("csc", "render")
    vol, name = volume(r, small=small)
    case["volume"] = vol
    if kind == "csc":
        # keep coding cheap: at most about 16^3 voxels
        vol["dims"] = [min(x, 16) for x in vol["dims"]] if r.random() < 0.9 else vol["dims"]
        case["props"] = csc_props(r, name, hostile)
        if r.random() < 0.25:
            case["dictionary"] = dictionary_spec(r)
            case["props"]["Auto"] = 0
    elif kind == "intensity":
        p = {}
        choice = array_choice(r, name) if hostile else pick(r, [None, name])
        if choice is not None:
            p["IntensityArray"] = choice
        p["Method"] = choose(r, ["Tzeng11", "Kniss3", 0, 1], [2, -1], hostile)
        case["props"] = p
    elif kind == "seeds_from_labels":
        p = {"LabelArray": choose(r, ["TrueLabel", "TrueLabel", "Label"], [name, "Nope", ""], hostile),
             "SliceAxis": choose(r, ["X", "Y", "Z", 0, 2], [3, -1], hostile),
             "NumberOfSlices": choose(r, [1, 3, 100], [-1, 0], hostile),
             "ErosionRadius": choose(r, [0, 1, 2, 70], [-1], hostile),
             "Fraction": choose(r, [1e-6, 0.5, 1.0], [-0.1, 0.0, 1.5, float("nan")], hostile),
             "MaxSeedsPerClassAndSlice": choose(r, [0, 5, 300], [-1], hostile), "RandomSeed": pick(r, [0, -1, 9]),
             "SeedArrayName": choose(r, ["Seeds", "Seeds", "X"], [""], hostile)}
        case["props"] = p
    elif kind == "scribble":
        n = vol["dims"]
        strokes = []
        for _ in range(pick(r, [0, 1, 1, 2, 3])):
            pts = []
            for _ in range(pick(r, [1, 2, 2, 3, 5])):
                pts += [pick(r, [r.uniform(-2, n[0] + 2), float("nan"), 1e9, 0.0]) if r.random() < 0.1
                        else r.uniform(-2, n[a] + 2) for a in range(3)]
            strokes.append(pts)
        case["strokes"] = strokes or [[0.0, 0.0, 0.0]]
        case["props"] = {"Label": choose(r, [0, 1, 2, 300, 2147483647], [-1], hostile),
                         "BrushRadius": choose(r, [0.0, 0.5, 1.5, 3.0, 1e4], [-1.0, float("nan"), float("inf")],
                                               hostile),
                         "SeedArrayName": choose(r, ["Seeds", "Seeds", "TrueLabel"], [""], hostile)}
        if r.random() < 0.2:
            vol["arrays"].append(label_array(r, "Seeds", 0, 3))
    elif kind == "accuracy":
        if not any(a["name"] == "Label" for a in vol["arrays"]):
            vol["arrays"].append(label_array(r, "Label"))
        case["props"] = {}
        if r.random() < 0.6:
            case["props"]["PredictedArray"] = pick(r, ["Label", "TrueLabel", "Nope", name, ""])
        if r.random() < 0.6:
            case["props"]["TrueArray"] = pick(r, ["TrueLabel", "Label", "Nope", name, ""])
    elif kind in ("forest", "apply", "render"):
        # the features need a one-component intensity most of the time
        if r.random() < 0.85:
            vol["arrays"] = [a for a in vol["arrays"] if a["name"] != name]
            a = intensity_array(r, name)
            a.pop("nan", None)
            a.pop("inf", None)
            vol["arrays"].insert(0, a)
        case["intensity_array"] = choose(r, [name], ["TrueLabel", "Nope"], hostile)
        case["method"] = pick(r, ["Tzeng11", "Kniss3"])
        if kind == "apply":
            case["model"] = {"kind": pick(r, ["valid", "valid", "truncated", "flipped", "garbage", "empty", "missing",
                                              "directory", "appended", "other_features", "header_only"]),
                             "seed": r.randrange(1 << 30)}
        else:
            case["seeds"] = seeds_volume(r, vol, hostile)
            if kind == "forest":
                case["props"] = forest_props(r, hostile)
            else:
                case["forest_props"] = {"NumberOfTrees": pick(r, [1, 3, 5])}
                case["display_props"] = {
                    "UncertaintyDisplay": choose(r, ["Off", "Fade", "Desaturate", 0, 1, 2], [3, -1], hostile),
                    "UncertaintyStrength": choose(r, [0.0, 0.5, 1.0], [-1.0, 2.0, float("nan")], hostile),
                    "UncertaintyArray": choose(r, ["Uncertainty", "Confidence"], ["Nope", name, "TrueLabel"],
                                               hostile),
                    "OpacityWeightedColor": pick(r, [0, 1]), "Shading": pick(r, [0, 1]),
                    "OpacityUnitDistance": choose(r, [1.0, 0.5, 3.0], [-1.0, 0.0, 1e-9, float("nan")], hostile),
                }
                if r.random() < 0.3:
                    case["display_props"]["ProbabilityArrays"] = pick(r, [[], ["Nope"], ["Probability_class2"]])
    return case


# -- worker side (numpy) --------------------------------------------------------------------------

def array_values(spec, grid):
    import numpy as np
    nx, ny, nz = grid
    if spec.get("cell"):
        nx, ny, nz = max(nx - 1, 1), max(ny - 1, 1), max(nz - 1, 1)
    n = nx * ny * nz
    g = np.random.default_rng(spec["seed"])
    comps = spec.get("components", 1)
    pattern = spec["pattern"]
    if pattern == "labels":
        lo, hi = spec["label_range"]
        v = g.integers(lo, hi + 1, size=n).astype(np.float64)
        if spec.get("missing") and hi - lo >= 2:
            v[v == lo + 1] = lo  # a class in the range that never occurs
        if "sparse" in spec:
            v[g.random(n) > spec["sparse"]] = 0
        if spec.get("fractional"):
            v[: max(1, n // 7)] += 0.5
    else:
        z, y, x = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
        if pattern == "noise":
            v = g.normal(size=n)
        elif pattern == "constant":
            v = np.full(n, float(g.integers(-3, 200)))
        elif pattern == "ramp":
            v = (x + 2.0 * y + 3.0 * z).ravel().astype(np.float64)
        else:
            c = [g.uniform(0, s) for s in (nx, ny, nz)]
            rad = max(1.0, 0.3 * max(nx, ny, nz))
            v = (((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) < rad ** 2).ravel() * 100.0
            v = v + g.normal(scale=10.0, size=n)
        if spec.get("const_region"):
            v[: n // 2] = v[0]
    dtype = np.dtype(spec["dtype"])
    if dtype.kind in "iu":
        info = np.iinfo(dtype)
        v = np.clip(np.nan_to_num(v), info.min, info.max)
    v = v.astype(dtype)
    if dtype.kind == "f":
        if spec.get("nan"):
            v[g.random(n) < spec["nan"]] = np.nan
        if spec.get("inf"):
            v[g.random(n) < spec["inf"]] = np.inf
    if comps > 1:
        v = np.stack([v] * comps, axis=1).copy()
    return v
