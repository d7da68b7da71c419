"""Random cases for the fuzz harness: plain data (JSON-able dicts) drawn from a seeded random
generator, so that a case number and the seed reproduce a case exactly. `generate` runs in the
driver (any Python 3); the array and dictionary builders run in the pvbatch worker (numpy)."""

import random

SIZES = [1, 1, 2, 3, 4, 5, 7, 8, 12, 16, 20, 24, 31, 32, 40, 48]
DTYPES = ["uint8", "int16", "uint16", "int32", "float32", "float64"]
KINDS = [("scene", 8), ("seeds_from_labels", 11), ("scribble", 10), ("intensity", 15), ("csc", 14),
         ("forest", 15), ("apply", 9), ("accuracy", 9), ("render", 9),
         # the second audit's generators: oblique grids, colliding and non-ASCII class
         # names, far and huge strokes, extreme values, thin volumes, damaged model files
         ("oblique", 8), ("class_names", 8), ("far_strokes", 8), ("extreme", 7), ("thin", 6),
         ("corrupt_model", 6)]
KIND_NAMES = [k for k, _ in KINDS]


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
    if r.random() < 0.4:
        # streamed in slabs of a random thickness (a voxel count below, at or above a plane's)
        p["StreamVoxels"] = choose(r, [0, -1, 1, 7, 50, 400, 5000], [-2, -1000], hostile)
        p["KeepStreamedCodes"] = pick(r, [0, 1])
    if hostile and r.random() < 0.3:
        p["SeedArray"] = pick(r, ["Seeds", "Strokes", "Nope", "Intensity", ""])
    if hostile and r.random() < 0.3:
        p["FeatureArrays"] = pick(r, [["TrueLabel"], ["Nope"], ["Tzeng11_Intensity"], ["Position_X", "Label"]])
    return p


def generate(seed, index, kinds=None):
    """Case `index` of the run with `seed`, of one of `kinds` (default: every kind), drawn by the
    kinds' weights."""
    r = random.Random(seed * 1000003 + index)
    chosen = [(k, w) for k, w in KINDS if kinds is None or k in kinds]
    total = sum(w for _, w in chosen)
    x = r.uniform(0, total)
    kind = chosen[-1][0]
    for k, w in chosen:
        if x < w:
            kind = k
            break
        x -= w
    hostile = r.random() < 0.4
    case = {"id": index, "seed": seed, "kind": kind, "hostile": hostile}
    if kind in SECOND_AUDIT:
        SECOND_AUDIT[kind](r, case)
        return case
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


# -- the second audit's kinds ---------------------------------------------------------------------

def rotation(r):
    """A direction matrix (row-major 3x3): 30 degrees about z as in the audit, or a random
    rotation about a random axis (an oblique MRI or CT)."""
    import math
    if r.random() < 0.4:
        axis, angle = [0.0, 0.0, 1.0], math.radians(30.0)
    else:
        axis = [r.gauss(0, 1) for _ in range(3)]
        angle = r.uniform(-math.pi, math.pi)
    n = math.sqrt(sum(a * a for a in axis)) or 1.0
    x, y, z = (a / n for a in axis)
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [t * x * x + c, t * x * y - s * z, t * x * z + s * y,
            t * x * y + s * z, t * y * y + c, t * y * z - s * x,
            t * x * z - s * y, t * y * z + s * x, t * z * z + c]


def plain_volume(r, d, classes=3, dtype="float32"):
    """An intensity with structures and its TrueLabel 1..classes: a volume every filter takes."""
    return {"dims": list(d), "arrays": [
        {"name": "Intensity", "dtype": dtype, "pattern": "shapes", "seed": r.randrange(1 << 30), "components": 1,
         "cell": False},
        {"name": "TrueLabel", "dtype": "int32", "pattern": "labels", "seed": r.randrange(1 << 30), "components": 1,
         "label_range": [1, classes], "cell": False}]}


def gen_oblique(r, case):
    """A grid with a direction matrix: a stroke at the world position of a voxel must paint that
    voxel (Seed Editor, Scribble); features must equal those of the axis-aligned grid (a rigid
    rotation moves no voxel relative to another) and keep the direction; seeds on the same grid
    without the rotation are another grid. Refusing an oblique grid by name is allowed."""
    d = [pick(r, [4, 6, 8, 12, 16, 20]) for _ in range(3)]
    vol = plain_volume(r, d)
    vol["direction"] = rotation(r)
    if r.random() < 0.3:
        vol["spacing"] = [pick(r, [0.5, 1.0, 2.0]) for _ in range(3)]
    if r.random() < 0.3:
        vol["origin"] = [r.uniform(-20, 20) for _ in range(3)]
    case["volume"] = vol
    case["target"] = pick(r, ["seed_editor", "scribble", "filter_bank", "intensity", "csc", "forest_seeds"])
    case["voxel"] = [r.randrange(n) for n in d]
    case["axis"] = pick(r, [0, 1, 2, 2, -1])
    if case["target"] == "csc":
        vol["dims"] = [min(n, 10) for n in d]
        case["voxel"] = [min(v, n - 1) for v, n in zip(case["voxel"], vol["dims"])]
        case["props"] = {"Levels": 1, "FilterSizes": [3], "AtomsPerLevel": 2, "LearningIterations": 1,
                         "CodingIterations": 2}
    elif case["target"] == "filter_bank":
        case["props"] = {"Scales": [0.7], "ScaleUnits": pick(r, [0, 1])}
    elif case["target"] == "forest_seeds":
        case["seeds_direction"] = pick(r, ["same", "identity"])


NAME_SETS = [["a_b_3", "a b", "a-b"], ["骨", "肉"], ["Zähne", "Zöhne"], ["a b", "a_b"], ["  ", "x"],
             ["a/b", "a\\b", "a.b"], ["Probability_a", "a"], ["é", "e"], ["bg", "BG"], ["a" * 300, "b"],
             ["tab\there", "tab here"], ["ñ", "n", "ｎ"], ["", "x"], ["same", "same"], ["класс", "клас"]]
NAME_CHARS = ["a", "b", "_", " ", "-", ".", "ä", "骨", "é", "1", "/", "'", '"', "%", "Ω"]


def gen_class_names(r, case):
    """Class names that sanitise alike or are not ASCII, through the Seed Editor's ClassNames or a
    volume's LabelNames, the Forest Classifier and the Probabilistic Volume: every class keeps its
    own Probability_ array, the names map to distinct arrays everywhere, and a renamed class is
    said so."""
    if r.random() < 0.7:
        names = list(pick(r, NAME_SETS))
    else:
        names = ["".join(pick(r, NAME_CHARS) for _ in range(pick(r, [1, 2, 3, 5]))) for _ in range(pick(r, [2, 3]))]
    case["names"] = names
    d = [pick(r, [8, 10, 12, 16]) for _ in range(3)]
    vol = plain_volume(r, d, classes=len(names))
    case["volume"] = vol
    case["path"] = pick(r, ["seed_editor", "label_names"])
    if case["path"] == "label_names":
        vol["label_names"] = names
    case["render"] = r.random() < 0.5


FAR = [3e9, -3e9, 1e15, -1e15, 1e30, 1e300, -1e300, 2.5e9]


def gen_far_strokes(r, case):
    """Strokes far outside the volume or with huge or tiny radii (Seed Editor, Scribble), on grids
    with x-spacing down to 1e-30: a stroke costs at most its footprint inside the volume, a stroke
    from inside the volume paints there, and a message prints the numbers given, not overflowed
    ones."""
    d = [pick(r, [4, 8, 16]) for _ in range(3)]
    vol = plain_volume(r, d)
    if r.random() < 0.3:
        vol["spacing"] = [pick(r, [1e-30, 1e-12, 1.0]), 1.0, 1.0]
    case["volume"] = vol
    case["target"] = pick(r, ["seed_editor", "scribble"])
    sx = vol.get("spacing", [1.0, 1.0, 1.0])
    strokes = []
    for _ in range(pick(r, [1, 1, 2])):
        inside = [r.uniform(0, (n - 1) * s) for n, s in zip(d, sx)]
        far = list(inside)
        for a in r.sample(range(3), pick(r, [1, 1, 2, 3])):
            far[a] = pick(r, FAR)
        points = pick(r, [[far], [inside, far], [far, inside], [far, [-v for v in far]]])
        strokes.append({"points": points, "radius": pick(r, [0.0, 0.5, 2.0, 1e6, 1e300, 1e-300]),
                        "axis": pick(r, [2, 2, 0, -1])})
    case["strokes"] = strokes


def gen_extreme(r, case):
    """Finite floats near +-1e30 and +-3e38 (and tiny ones) into Filter Bank, Intensity and CSC
    Features: features stay finite, or the input is refused naming its range."""
    d = [pick(r, [6, 8, 12, 16]) for _ in range(3)]
    vol = plain_volume(r, d, dtype=pick(r, ["float32", "float32", "float64"]))
    a = vol["arrays"][0]
    a["pattern"] = pick(r, ["shapes", "noise", "ramp"])
    a["scale_to"] = pick(r, [1e30, -1e30, 3e38, -3e38, 1.9e30, 1e-30, 1e20])
    a["extreme_mode"] = pick(r, ["whole", "spikes", "offset"])
    case["volume"] = vol
    case["target"] = pick(r, ["filter_bank", "intensity", "csc"])
    if case["target"] == "csc":
        vol["dims"] = [min(n, 10) for n in d]
        case["props"] = {"Levels": 1, "FilterSizes": [3], "AtomsPerLevel": 2, "LearningIterations": 1,
                         "CodingIterations": 2, "Normalize": pick(r, [0, 1])}
    elif case["target"] == "filter_bank":
        case["props"] = {"Scales": pick(r, [[0.7], [0.7, 1.6]])}


def gen_thin(r, case):
    """A few slices of a scan (64x64x2 and the like): features work, or the message proposes a
    remedy that works."""
    d = list(pick(r, [[64, 64, 2], [64, 64, 1], [32, 32, 3], [64, 2, 64], [2, 48, 48], [96, 96, 2]]))
    case["volume"] = plain_volume(r, d)
    case["target"] = pick(r, ["filter_bank", "filter_bank", "intensity", "csc"])
    case["props"] = {"Levels": 1, "FilterSizes": [5], "AtomsPerLevel": 2, "LearningIterations": 1,
                     "CodingIterations": 2} if case["target"] == "csc" else {}


def gen_corrupt_model(r, case):
    """A .svrf the Forest Classifier wrote, with bytes flipped or cut off, through Apply Forest:
    refused naming the file, or (a byte provably irrelevant) the identical labels."""
    case["method"] = pick(r, ["Tzeng11", "Kniss3"])
    case["damage"] = pick(r, ["flip", "flip", "flips", "truncate", "append"])
    case["damage_seed"] = r.randrange(1 << 30)


SECOND_AUDIT = {"oblique": gen_oblique, "class_names": gen_class_names, "far_strokes": gen_far_strokes,
                "extreme": gen_extreme, "thin": gen_thin, "corrupt_model": gen_corrupt_model}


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
    if spec.get("scale_to"):
        # finite extremes: the whole volume scaled to the value, a few spikes of it, or a huge
        # offset with ordinary variations on top (lost to rounding in float32)
        peak = spec["scale_to"]
        unit = v / max(float(np.max(np.abs(v))), 1e-300)
        if spec["extreme_mode"] == "whole":
            v = unit * peak
        elif spec["extreme_mode"] == "spikes":
            v = unit.copy()
            v[g.random(n) < 0.02] = peak
        else:
            v = peak + unit * abs(peak) * 1e-3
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
