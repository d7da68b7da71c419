"""One pvbatch process of the fuzz harness: runs the cases of a batch file, one after the other,
and appends one JSON line per case to the report file (a "start" line before the case, an
outcome line after it), flushed at once: when the process dies, the driver knows which case
killed it.

    pvbatch --dr fuzz_worker.py <plugin> <batch.json> <report.jsonl> <scratch dir>

A case ends in one of
- "result": the filter produced output and every check of it held;
- "error":  the filter refused with a message of its own (a SparseVR class, naming the problem);
- "violation": anything else -- a Python exception, output with an error, an error without a
  message, non-finite or impossible output, features computed from a label array, or a
  modified input. The driver counts crashes and hangs itself.
"""

import json
import os
import re
import sys
import time
import traceback

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIntArray, vtkLogger, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkMultiBlockDataSet

import fuzz_cases as C

plugin, batch_path, report_path, scratch = sys.argv[1:5]
LoadPlugin(plugin, remote=False, ns=globals())

# messages are captured, never printed: the outcome line carries them
window = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(window)
if not os.environ.get("SPARSEVR_FUZZ_VERBOSE"):
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
report = open(report_path, "a")

SPARSEVR_CLASSES = ("vtkSyntheticSceneSource", "vtkSeedsFromLabels", "vtkScribbleSeeds", "vtkSeedEditor",
                    "vtkIntensityFeatures", "vtkFilterBankFeatures",
                    "vtkHierarchicalCSCFeatures", "vtkForestClassifier", "vtkApplyForest", "vtkClassificationAccuracy",
                    "vtkProbabilisticVolumeCompositor", "vtkProbabilisticVolumeRepresentation")
# what a message a user reads must never contain
UNCLEAR = ("internal:", "std::", "bad_alloc", "basic_string", "Unable to allocate", "vector::", "stoi", "nan%")


def emit(record):
    report.write(json.dumps(record) + "\n")
    report.flush()


# -- data ---------------------------------------------------------------------------------------

def make_image(spec):
    image = vtkImageData()
    nx, ny, nz = spec["dims"]
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*spec.get("spacing", (1.0, 1.0, 1.0)))
    image.SetOrigin(*spec.get("origin", (0.0, 0.0, 0.0)))
    if spec.get("direction"):
        image.SetDirectionMatrix(*spec["direction"])
    for array in spec["arrays"]:
        values = C.array_values(array, spec["dims"])
        vtk_array = numpy_to_vtk(values, deep=1)
        vtk_array.SetName(array["name"])
        target = image.GetCellData() if array.get("cell") else image.GetPointData()
        target.AddArray(vtk_array)
    if spec.get("active"):
        image.GetPointData().SetActiveScalars(spec["active"])
    if spec.get("label_names") is not None:
        from vtkmodules.vtkCommonCore import vtkStringArray
        names = vtkStringArray()
        names.SetName("LabelNames")
        for n in spec["label_names"]:
            names.InsertNextValue(n)
        image.GetFieldData().AddArray(names)
    return image


def producer(data):
    source = PVTrivialProducer()
    source.GetClientSideObject().SetOutput(data)
    source.UpdatePipeline()
    return source


def snapshot(data):
    """Copies of every point and cell array, to check the input is left as it was."""
    out = {}
    for kind, attrs in (("p", data.GetPointData()), ("c", data.GetCellData())):
        for i in range(attrs.GetNumberOfArrays()):
            a = attrs.GetArray(i)
            if a is not None:
                out[kind + a.GetName()] = vtk_to_numpy(a).copy()
    return out


def same_snapshot(a, b):
    if a.keys() != b.keys():
        return False
    return all(np.array_equal(a[k], b[k], equal_nan=True) for k in a)


# -- outcome ------------------------------------------------------------------------------------

def classify(case, proxy, output, errors, warnings, checks):
    """The outcome of one case from its messages and output."""
    if errors:
        own = [e for e in errors if e.startswith(SPARSEVR_CLASSES)]
        if not own:
            return "violation", "an error without a SparseVR message: " + " | ".join(errors)[:400]
        text = " ".join(own)
        for bad in UNCLEAR:
            if bad in " ".join(errors):
                return "violation", "an unclear message (%r): %s" % (bad, " | ".join(errors)[:400])
        if checks.get("refusal_problems"):
            # what a refusal of this case must say (the value, the file, the direction matrix)
            return "violation", "; ".join(checks["refusal_problems"])[:300] + ": " + text[:300]
        display_only = case["kind"] == "render" and all(
            e.startswith(("vtkProbabilisticVolumeCompositor", "vtkProbabilisticVolumeRepresentation")) for e in own)
        if output is not None and checks.get("has_results") and not display_only and not checks.get("partial"):
            # (a display setting the representation refuses leaves the forest's output as it is)
            return "violation", "output results despite the error: " + text[:300]
        return "error", text[:600]
    problems = checks.get("problems", [])
    if problems:
        return "violation", "; ".join(problems)[:600]
    return "result", ("; ".join(warnings))[:300]


def messages():
    """(errors, warnings) captured since the case began, each "vtkClass (0x...): text"."""
    errors, warnings = [], []
    text = window.GetOutput()
    if isinstance(text, bytes):
        # VTK's wrapping hands over a message that is not UTF-8 as bytes: VTK's legacy reader
        # echoes the bytes of a damaged dictionary file (seed 7, case 658)
        text = text.decode("utf-8", errors="replace")
    for block in text.split("\n\n"):
        lines = block.strip().split("\n", 1)
        if len(lines) < 2:
            continue
        head, body = lines[0], lines[1].replace("\n", " ")
        if head.startswith("ERROR"):
            errors.append(body)
        elif "Warning" in head:
            warnings.append(body)
    return errors, warnings


def reset_messages():
    global window
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)


# -- models and dictionaries ------------------------------------------------------------------------

_valid_models = {}


def valid_model(method):
    """A small trained forest saved to the scratch folder (once per method and process)."""
    if method not in _valid_models:
        path = os.path.join(scratch, "valid-%s-%d.svrf" % (method, os.getpid()))
        scene = SyntheticScene(Scene="Alphabet", Dimensions=[12, 12, 12])
        features = IntensityFeatures(Input=scene, Method=method)
        seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2)
        forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=3, ModelFileName=path)
        forest.UpdatePipeline()
        for proxy in (forest, seeds, features, scene):
            Delete(proxy)
        _valid_models[method] = open(path, "rb").read()
    return _valid_models[method]


def make_model_file(spec, method):
    import random
    r = random.Random(spec["seed"])
    kind = spec["kind"]
    path = os.path.join(scratch, "model-%d.svrf" % os.getpid())
    if kind == "missing":
        return os.path.join(scratch, "no-such-model.svrf")
    if kind == "directory":
        return scratch
    other = {"Tzeng11": "Kniss3", "Kniss3": "Tzeng11"}[method]
    data = bytearray(valid_model(other if kind == "other_features" else method))
    if kind == "truncated":
        data = data[: r.randrange(len(data))]
    elif kind == "flipped":
        for _ in range(r.choice([1, 2, 8, 64])):
            i = r.randrange(len(data))
            data[i] ^= 1 << r.randrange(8)
    elif kind == "garbage":
        data = bytearray(r.getrandbits(8) for _ in range(r.choice([0, 7, 100, 5000])))
    elif kind == "empty":
        data = bytearray()
    elif kind == "appended":
        data += bytearray(r.getrandbits(8) for _ in range(r.choice([1, 100])))
    elif kind == "header_only":
        data = data[:16]
    with open(path, "wb") as f:
        f.write(bytes(data))
    return path


def make_dictionary(spec):
    """A Dictionary input: valid, or broken in one way."""
    import random
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    r = random.Random(spec["seed"])
    g = np.random.default_rng(spec["seed"])
    kind, size, atoms = spec["kind"], spec["size"], spec["atoms"]

    def level(sz, k):
        block = vtkImageData()
        block.SetDimensions(sz, sz, sz)
        for a in range(k):
            values = g.normal(size=sz ** 3).astype(np.float32)
            if kind == "nan" and a == k - 1:
                values[0] = np.nan
            if kind == "wrong_tuples" and a == 0:
                values = values[: max(1, sz ** 3 - 3)]
            arr = numpy_to_vtk(values, deep=1)
            arr.SetName("Atom_%d" % (a + 1 if kind == "no_atoms" else a))
            block.GetPointData().AddArray(arr)
        return block

    if kind == "single":
        return level(size, atoms)
    blocks = vtkMultiBlockDataSet()
    if kind == "empty":
        return blocks
    sz = 40 if kind == "big_atoms" else size
    for m in range(spec["levels"]):
        blocks.SetBlock(m, level(sz, atoms))
    if kind == "extra_poly":
        sphere = vtkSphereSource()
        sphere.Update()
        blocks.SetBlock(spec["levels"], sphere.GetOutput())
    if kind.startswith("file_"):
        # one level through a legacy file, damaged as text
        from vtkmodules.vtkIOLegacy import vtkDataSetWriter, vtkDataSetReader
        path = os.path.join(scratch, "dictionary-%d.vtk" % os.getpid())
        writer = vtkDataSetWriter()
        writer.SetFileName(path)
        writer.SetInputData(level(size, atoms))
        writer.SetFileTypeToASCII()
        writer.Write()
        text = open(path).read()
        if kind == "file_truncated":
            text = text[: r.randrange(len(text))]
        elif kind == "file_garbled":
            chars = list(text)
            for _ in range(r.choice([1, 5, 50])):
                i = r.randrange(len(chars))
                chars[i] = r.choice(["x", "-", "9", " ", "\n", "e", "."])
            text = "".join(chars)
        open(path, "w").write(text)
        reader = vtkDataSetReader()
        reader.SetFileName(path)
        reader.Update()
        out = reader.GetOutput()
        return out if out is not None and out.IsA("vtkImageData") else vtkImageData()
    return blocks


def set_properties(proxy, props):
    """Sets each property; a value ParaView's Python layer itself refuses ends the case as an
    error of ParaView's (its own message), not of SparseVR."""
    for name, value in props.items():
        try:
            setattr(proxy, name, value)
        except Exception as e:
            raise Refused("ParaView refused %s = %r: %s" % (name, value, e))


class Refused(Exception):
    pass


# -- running a case -----------------------------------------------------------------------------

def run_case(case):
    reset_messages()
    checks = {"problems": []}
    kind = case["kind"]

    keep = keep_made
    if kind in C.SECOND_AUDIT:
        return run_second_audit_case(case, checks)
    inputs = {}
    for key in ("volume", "seeds"):
        if key in case:
            data = make_image(case[key])
            inputs[key] = (data, snapshot(data), keep(producer(data)))
    proxy = None
    extra = {}
    if kind == "scene":
        proxy = keep(SyntheticScene())
        set_properties(proxy, case["props"])
    elif kind in ("csc", "intensity", "seeds_from_labels", "scribble", "accuracy"):
        source = inputs["volume"][2]
        if kind == "csc":
            if case.get("dictionary"):
                dictionary = keep(producer(make_dictionary(case["dictionary"])))
                proxy = keep(HierarchicalCSCFeatures(Input=source, Dictionary=dictionary))
            else:
                proxy = keep(HierarchicalCSCFeatures(Input=source))
        elif kind == "intensity":
            proxy = keep(IntensityFeatures(Input=source))
        elif kind == "seeds_from_labels":
            proxy = keep(SeedsFromLabels(Input=source))
        elif kind == "scribble":
            strokes = [keep(PolyLineSource(Points=s)) for s in case["strokes"]]
            proxy = keep(Scribble(Input=source, Strokes=strokes))
        elif kind == "accuracy":
            proxy = keep(ClassificationAccuracy(Input=source))
        set_properties(proxy, case["props"])
    elif kind in ("forest", "apply", "render"):
        source = inputs["volume"][2]
        features = keep(IntensityFeatures(Input=source, IntensityArray=case["intensity_array"], Method=case["method"]))
        if kind == "apply":
            model = make_model_file(case["model"], case["method"])
            proxy = keep(ApplyForest(Input=features, ModelFileName=model))
        else:
            seeds = inputs["seeds"][2]
            proxy = keep(ForestClassifier(Input=features, Seeds=seeds))
            set_properties(proxy, case["props"] if kind == "forest" else case["forest_props"])
    proxy.UpdatePipeline()
    output = servermanager.Fetch(proxy)
    if kind == "render":
        extra["render"] = render(proxy, case)
    errors, warnings = messages()
    if kind == "forest" and case["props"].get("StreamVoxels", 0) > 0 and not errors and output is not None:
        # a streamed classification is the whole-volume one bit for bit
        whole = keep(ForestClassifier(Input=features, Seeds=seeds))
        set_properties(whole, dict(case["props"], StreamVoxels=-1))
        whole.UpdatePipeline()
        reference = servermanager.Fetch(whole)
        more_errors, _ = messages()
        got = output.GetPointData().GetArray("Label")
        want = reference.GetPointData().GetArray("Label") if reference is not None else None
        if not more_errors and (got is None) != (want is None):
            checks["problems"].append("streamed and whole-volume outputs differ in having labels")
        elif not more_errors and got is not None and not np.array_equal(vtk_to_numpy(got), vtk_to_numpy(want)):
            checks["problems"].append("streamed labels differ from the whole-volume path's at %d voxels"
                                      % int(np.sum(vtk_to_numpy(got) != vtk_to_numpy(want))))
    check_output(case, output, inputs, checks, errors)
    return classify(case, proxy, output, errors, warnings, checks)


MADE = []


def keep_made(proxy):
    """Keeps a proxy for deletion when the case ends."""
    MADE.append(proxy)
    return proxy


def delete_made():
    for p in reversed(MADE):
        try:
            Delete(p)
        except Exception:
            pass
    del MADE[:]


def render(forest, case):
    import sparsevr_volume
    view = CreateView("RenderView")
    view.ViewSize = [96, 96]
    display = sparsevr_volume.show(forest, view)
    try:
        set_properties(display, case["display_props"])
        view.StillRender()
    finally:
        Delete(view)
    return True
    Delete(view)
    return True


def check_output(case, output, inputs, checks, errors):
    problems = checks["problems"]
    kind = case["kind"]
    for key, (data, before, _) in inputs.items():
        if not same_snapshot(before, snapshot(data)):
            problems.append("the %s input was modified" % key)
    if output is None:
        return
    if kind == "accuracy":
        checks["has_results"] = output.GetNumberOfRows() > 0
        if checks["has_results"]:
            dice = vtk_to_numpy(output.GetColumnByName("Dice"))
            # NaN where a class is absent from both arrays (documented)
            if not np.all(np.isnan(dice) | ((dice >= 0) & (dice <= 1))):
                problems.append("Dice outside [0, 1]")
        return
    pd = output.GetPointData() if hasattr(output, "GetPointData") else None
    if pd is None:
        return
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    produced = [n for n in names if n and (n.startswith(("CSC_", "FB_", "Tzeng11_", "Kniss3_", "Probability_")) or n in
                                           ("Seeds", case.get("seed_array_name", "Seeds"), "Label"))]
    checks["has_results"] = bool(produced) and output.GetNumberOfPoints() > 0
    if errors or not checks["has_results"]:
        return
    for n in produced:
        values = vtk_to_numpy(pd.GetArray(n))
        if values.dtype.kind == "f" and not np.all(np.isfinite(values)):
            problems.append("array %s has non-finite values" % n)
            break
    if kind in ("forest", "apply", "render"):
        # 8-bit probabilities (ProbabilityPrecision) stand for value / 255
        probs = [vtk_to_numpy(pd.GetArray(n)) for n in names if n.startswith("Probability_")]
        in_bytes = any(p.dtype == np.uint8 for p in probs)
        probs = [p / 255.0 if p.dtype == np.uint8 else p for p in probs]
        if probs:
            total = np.sum(probs, axis=0)
            if not np.allclose(total, 1.0, atol=1e-3 + (0.5 / 255 * len(probs) if in_bytes else 0.0)):
                problems.append("probabilities do not sum to 1")
        fd = output.GetFieldData()
        fn = fd.GetAbstractArray("FeatureNames")
        used = [fn.GetValue(i) for i in range(fn.GetNumberOfValues())] if fn else []
        named = case.get("props", {}).get("FeatureArrays", []) if kind == "forest" else []
        if any(C.is_answer_name(u) and u not in named for u in used):
            problems.append("the forest trained on label arrays nobody named: %s" % used)
    if kind in ("csc", "intensity"):
        check_source_array(case, output, inputs["volume"][0], problems)


def check_source_array(case, output, data, problems):
    """Features must come from the array the user named (or, when none is named, from a data
    array): never from a label array nobody asked for."""
    named = case["props"].get("Scalars" if case["kind"] == "csc" else "IntensityArray")
    pd = data.GetPointData()
    if named:
        source = named
    else:
        # the documented default: the active point scalars when they fit and are data, else the
        # first one-component data array (any data array is acceptable then, never a label)
        active = pd.GetScalars()
        source = active.GetName() if active is not None and active.GetName() else None
        if source is None or C.is_answer_name(source) or active.GetNumberOfComponents() != 1:
            source = None
    candidates = {}
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        if a is not None and a.GetNumberOfComponents() == 1:
            candidates[a.GetName()] = vtk_to_numpy(a).astype(np.float64)
    opd = output.GetPointData()
    if case["kind"] == "intensity":
        feature = opd.GetArray("Tzeng11_Intensity") or opd.GetArray("Kniss3_Intensity")
        if feature is None:
            problems.append("no intensity feature in the output")
            return
        f = vtk_to_numpy(feature).astype(np.float64)
        matches = [n for n, v in candidates.items() if v.shape == f.shape and np.allclose(v, f, rtol=1e-5, atol=1e-4)]
        used = [m for m in matches if m == source] or matches
    else:
        scale = output.GetFieldData().GetArray("CSC_L1_InputScale")
        if scale is None or case["props"].get("Normalize", 1) == 0:
            return
        mean = scale.GetValue(0)
        matches = [n for n, v in candidates.items() if abs(float(np.mean(v)) - mean) <= 1e-3 * (1 + abs(mean))]
        used = [m for m in matches if m == source] or matches
    if not used:
        problems.append("features match no input array")
        return
    if source is not None and source not in used:
        problems.append("features computed from %s, not the named %s" % (used, source))
    elif source is None and all(C.is_answer_name(u) for u in used) and not named:
        problems.append("features computed from the label array %s that nobody named" % used)


# -- the second audit's kinds (fuzz_cases.SECOND_AUDIT) ---------------------------------------------

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


# an object's address, "vtkSeedEditor (0x563fb9e71480)", which NUMBER would read as numbers
# (9e71480, i.e. inf: seed 3's case 239 was flagged for it)
ADDRESS = re.compile(r"0x[0-9a-fA-F]+")


def numbers_in(text):
    """The numbers a message prints; a range "1..1e+30" is two numbers (NUMBER alone reads "1."
    and ".1e+30"), an address none."""
    out = []
    for token in NUMBER.findall(ADDRESS.sub(" ", text).replace("..", " ")):
        try:
            out.append(float(token))
        except ValueError:
            pass
    return out


def names_value(text, value, rtol=0.01):
    """True when `text` prints a number within rtol of `value`."""
    return any(abs(n - value) <= rtol * abs(value) for n in numbers_in(text))


def run_proxy(proxy):
    """Updates a proxy; (output, errors, warnings) of this update alone."""
    reset_messages()
    proxy.UpdatePipeline()
    output = servermanager.Fetch(proxy)
    errors, warnings = messages()
    return output, errors, warnings


def point_arrays(data, skip=("Position_",)):
    pd = data.GetPointData()
    out = {}
    for i in range(pd.GetNumberOfArrays()):
        name = pd.GetArrayName(i)
        if name and not name.startswith(skip):
            out[name] = vtk_to_numpy(pd.GetArray(i)).astype(np.float64)
    return out


def seeds_at(data, voxel, name="Seeds"):
    array = data.GetPointData().GetArray(name) if data is not None else None
    if array is None:
        return None
    nx, ny, nz = data.GetDimensions()
    values = vtk_to_numpy(array).reshape(nz, ny, nx)
    return values, int(values[voxel[2], voxel[1], voxel[0]])


def direction_of(data):
    m = data.GetDirectionMatrix()
    return [m.GetElement(i, j) for i in range(3) for j in range(3)]


def feature_filter(target, source, props):
    if target == "filter_bank":
        proxy = FilterBankFeatures(Input=source)
    elif target == "intensity":
        proxy = IntensityFeatures(Input=source)
    else:
        proxy = HierarchicalCSCFeatures(Input=source)
    set_properties(proxy, props)
    return keep_made(proxy)


def finish(case, output, errors, warnings, checks, inputs=()):
    """The outcome, with the harness's checks of the output (non-finite values, modified input)."""
    check_output(dict(case, kind="second_audit"), output, dict(inputs), checks, errors)
    return classify(case, None, output, errors, warnings, checks)


def run_second_audit_case(case, checks):
    data = source = None
    inputs = {}
    if "volume" in case:
        data = make_image(case["volume"])
        source = keep_made(producer(data))
        inputs["volume"] = (data, snapshot(data), source)
    return SECOND_AUDIT_RUNNERS[case["kind"]](case, data, source, inputs, checks)


def run_oblique(case, data, source, inputs, checks):
    problems, refusal = checks["problems"], checks.setdefault("refusal_problems", [])
    target, voxel = case["target"], case["voxel"]
    # the Seed Editor reports bad strokes as an error and still applies the others (documented)
    checks["partial"] = target == "seed_editor"
    world = [0.0, 0.0, 0.0]
    data.TransformIndexToPhysicalPoint(voxel[0], voxel[1], voxel[2], world)
    if target in ("seed_editor", "scribble"):
        if target == "seed_editor":
            proxy = keep_made(SeedEditor(Input=source, ClassNames=["a", "b"],
                                         Strokes=[0, 1, 0.0, case["axis"], 1] + world))
        else:
            line = keep_made(PolyLineSource(Points=world))
            proxy = keep_made(Scribble(Input=source, Strokes=[line], BrushRadius=0.0, Label=1))
        output, errors, warnings = run_proxy(proxy)
        if errors:
            if not re.search("direction|oblique", " ".join(errors), re.I):
                refusal.append("an oblique grid refused without naming its direction matrix")
        else:
            painted = seeds_at(output, voxel)
            if painted is None:
                problems.append("no Seeds array in the output")
            elif painted[1] != 1:
                hit = np.argwhere(painted[0] > 0)[:, ::-1].tolist()[:4]
                problems.append("a stroke at the world position of voxel %s of an oblique grid painted %s"
                                % (voxel, hit or "nothing"))
            if output is not None and not np.allclose(direction_of(output), case["volume"]["direction"]):
                problems.append("the output lost the input's direction matrix")
        return finish(case, output, errors, warnings, checks, inputs)
    if target == "forest_seeds":
        seeds_spec = {"dims": case["volume"]["dims"], "arrays": [
            {"name": "Seeds", "dtype": "int32", "pattern": "labels", "seed": case["volume"]["arrays"][1]["seed"],
             "components": 1, "label_range": [0, 3], "sparse": 0.3, "cell": False}]}
        for key in ("spacing", "origin"):
            if key in case["volume"]:
                seeds_spec[key] = case["volume"][key]
        if case["seeds_direction"] == "same":
            seeds_spec["direction"] = case["volume"]["direction"]
        seeds = keep_made(producer(make_image(seeds_spec)))
        features = keep_made(IntensityFeatures(Input=source))
        proxy = keep_made(ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=3))
        output, errors, warnings = run_proxy(proxy)
        if case["seeds_direction"] != "same" and not errors:
            problems.append("seeds on the same extent, origin and spacing but without the input's direction matrix "
                            "(another grid in the world) were used")
        return finish(case, output, errors, warnings, checks, inputs)
    # features: a rigid rotation moves no voxel relative to another, so the oblique grid's
    # features are the axis-aligned grid's
    aligned_spec = dict(case["volume"])
    aligned_spec.pop("direction")
    aligned = keep_made(producer(make_image(aligned_spec)))
    reference, ref_errors, _ = run_proxy(feature_filter(target, aligned, case.get("props", {})))
    output, errors, warnings = run_proxy(feature_filter(target, source, case.get("props", {})))
    if errors and not ref_errors and not re.search("direction|oblique", " ".join(errors), re.I):
        refusal.append("an oblique grid refused (the axis-aligned one is not) without naming its direction matrix")
    if not errors and not ref_errors and output is not None and reference is not None:
        got, want = point_arrays(output), point_arrays(reference)
        differ = [n for n in want if n not in got or not np.allclose(got[n], want[n], rtol=1e-4, atol=1e-5,
                                                                       equal_nan=True)]
        if differ:
            problems.append("features of the oblique grid differ from the axis-aligned grid's: %s" % differ[:4])
        if not np.allclose(direction_of(output), case["volume"]["direction"]):
            problems.append("the output lost the input's direction matrix")
    return finish(case, output, errors, warnings, checks, inputs)


def class_name_strokes(case):
    """One brush stroke per class, class c on slice c (mod the z size), across x."""
    nx, ny, nz = case["volume"]["dims"]
    flat = []
    for c in range(len(case["names"])):
        z, y = float(c % nz), float((ny // 2 + 2 * c) % ny)
        flat += [0, c + 1, 1.0, 2, 2, 0.0, y, z, float(nx - 1), y, z]
    return flat


def run_class_names(case, data, source, inputs, checks):
    problems = checks["problems"]
    names = case["names"]
    checks["partial"] = case["path"] == "seed_editor"
    if case["path"] == "seed_editor":
        seeds = keep_made(SeedEditor(Input=source, ClassNames=names, Strokes=class_name_strokes(case)))
    else:
        seeds = keep_made(SeedsFromLabels(Input=source, NumberOfSlices=3))
    features = keep_made(IntensityFeatures(Input=source))
    forest = keep_made(ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=3))
    output, errors, warnings = run_proxy(forest)
    if errors or output is None:
        return finish(case, output, errors, warnings, checks, inputs)
    fd = output.GetFieldData().GetAbstractArray("LabelNames")
    got = [fd.GetValue(i) for i in range(fd.GetNumberOfValues())] if fd else []
    arrays = [n for n in point_arrays(output) if n.startswith("Probability_")]
    if len(set(got)) != len(got):
        problems.append("LabelNames %r are not distinct" % got)
    if len(arrays) != len(got):
        problems.append("%d classes %r but %d Probability_ arrays %r (one class's array replaced another's)"
                        % (len(got), got, len(arrays), arrays))
    # (a blank name becomes class<k> by default; any other renaming is said)
    renamed = [(a, b) for a, b in zip(names, got) if a != b and a.strip()]
    if renamed and not warnings:
        problems.append("classes %r renamed %r without a warning" % (names, got))
    if case["render"] and not problems:
        import sparsevr_volume
        view = CreateView("RenderView")
        view.ViewSize = [64, 64]
        try:
            display = sparsevr_volume.show(forest, view)
            classes = sparsevr_volume._classes(display)
            shown = [c[1] for c in classes]
            if shown != got:
                problems.append("the Probabilistic Volume shows the classes %r, the forest's LabelNames are %r"
                                % (shown, got))
            by_label = [sparsevr_volume.class_array_name(display, k + 1) for k in range(len(got))]
            if len(set(by_label)) != len(by_label):
                problems.append("labels map to the same array in the Probabilistic Volume: %r" % by_label)
            for k, name in enumerate(got):
                if sparsevr_volume.class_array_name(display, name) != by_label[k]:
                    problems.append("class %r maps to another array than label %d" % (name, k + 1))
        except ValueError as e:
            problems.append("sparsevr_volume: %s" % e)
        finally:
            Delete(view)
    return finish(case, output, errors, warnings, checks, inputs)


def run_far_strokes(case, data, source, inputs, checks):
    problems, refusal = checks["problems"], checks.setdefault("refusal_problems", [])
    strokes = case["strokes"]
    checks["partial"] = case["target"] == "seed_editor"
    if case["target"] == "seed_editor":
        flat = []
        for s in strokes:
            flat += [0, 1, s["radius"], s["axis"], len(s["points"])] + [x for p in s["points"] for x in p]
        proxy = keep_made(SeedEditor(Input=source, ClassNames=["a", "b"], Strokes=flat))
    else:
        lines = [keep_made(PolyLineSource(Points=[x for p in s["points"] for x in p])) for s in strokes]
        proxy = keep_made(Scribble(Input=source, Strokes=lines, BrushRadius=strokes[0]["radius"], Label=1))
    output, errors, warnings = run_proxy(proxy)
    # every large number a message prints is one the user gave (a coordinate or radius, in world
    # units or voxels), not an overflowed one
    spacing = case["volume"].get("spacing", [1.0, 1.0, 1.0])
    given = [x for s in strokes for p in s["points"] for x in p] + [s["radius"] for s in strokes]
    # and the slice a slice stroke paints, the one nearest to the mean of its points' index on its
    # axis, which the message names as such when the points are on several slices
    means = [sum(p[s["axis"]] for p in s["points"]) / len(s["points"]) / spacing[s["axis"]]
             for s in strokes if s["axis"] >= 0 and case["target"] == "seed_editor"]
    candidates = given + [x / sp for x in given for sp in spacing] + means
    for n in numbers_in(" ".join(errors + warnings)):
        if abs(n) >= 1e9 and not any(abs(n - c) <= 0.01 * abs(c) + 1.0 for c in candidates):
            (refusal if errors else problems).append("a message prints %g, which is none of the coordinates or radii "
                                                     "given (overflowed?)" % n)
            break
    if not errors and output is not None:
        nx, ny, nz = case["volume"]["dims"]
        starts_inside = any(all(0 <= p[a] <= (n - 1) * sp for a, (n, sp) in enumerate(zip((nx, ny, nz), spacing)))
                            for s in strokes for p in s["points"][:2] if len(s["points"]) == 2)
        painted = seeds_at(output, [0, 0, 0])
        if starts_inside and painted is not None and not np.any(painted[0] > 0):
            problems.append("a stroke from inside the volume to far outside painted nothing")
    return finish(case, output, errors, warnings, checks, inputs)


def run_extreme(case, data, source, inputs, checks):
    refusal = checks.setdefault("refusal_problems", [])
    proxy = feature_filter(case["target"], source, case.get("props", {}))
    output, errors, warnings = run_proxy(proxy)
    if errors:
        values = vtk_to_numpy(data.GetPointData().GetArray("Intensity")).astype(np.float64)
        peak = float(np.max(np.abs(values)))
        low, high = float(np.min(values)), float(np.max(values))
        text = " ".join(errors)
        # CSC with Normalize off refuses a Lambda at least the input's lambda_max, naming it: a
        # number derived from the range that says what works (a Lambda below it), accepted when
        # that Lambda is (a lambda_max of 0 or beyond float is no remedy and stays flagged)
        lambda_max = re.search(r"lambda_max \(([^)]*)\) of the level's input", text)
        bound = float(lambda_max.group(1)) if lambda_max else 0.0
        if case["target"] == "csc" and 0.0 < bound < 3.4e38:
            _, again, _ = run_proxy(feature_filter("csc", source, dict(case.get("props", {}), Lambda=0.1 * bound)))
            if again:
                refusal.append("the Lambda below lambda_max (%g) the message proposes is refused too: %s"
                               % (bound, " ".join(again)[:200]))
        elif not (names_value(text, peak) or names_value(text, low) or names_value(text, high)):
            refusal.append("extreme values (largest magnitude %g) refused without naming their range" % peak)
    return finish(case, output, errors, warnings, checks, inputs)


def remedies(text):
    """The settings a Filter Bank refusal proposes: (description, properties) pairs."""
    out = []
    m = re.search(r"Scales below ([0-9.]+)", text)
    if m:
        below = float(m.group(1))
        out.append(("Scales %g" % (0.95 * below), {"Scales": [round(0.95 * below, 3)]}))
    if "ScaleUnits" in text or "Smallest Spacing" in text:
        out.append(("ScaleUnits Smallest Spacing", {"ScaleUnits": 1}))
    return out


def run_thin(case, data, source, inputs, checks):
    problems = checks["problems"]
    proxy = feature_filter(case["target"], source, case.get("props", {}))
    output, errors, warnings = run_proxy(proxy)
    if errors and case["target"] == "filter_bank":
        proposed = remedies(" ".join(errors))
        tried = []
        for what, props in proposed:
            _, again, _ = run_proxy(feature_filter("filter_bank", source, dict(case.get("props", {}), **props)))
            tried.append("%s: %s" % (what, "refused" if again else "works"))
            if not again:
                break
        else:
            if proposed:
                problems.append("a %s volume is refused and none of the remedies the message proposes works (%s)"
                                % ("x".join(map(str, case["volume"]["dims"])), "; ".join(tried)))
        if problems:
            return "violation", "; ".join(problems)[:300] + ": " + " ".join(errors)[:300]
    return finish(case, output, errors, warnings, checks, inputs)


_reference_labels = {}


def reference_features(method):
    """The training volume's features and the labels its valid model gives them (kept for the
    process: every damaged copy of the model is applied to the same features)."""
    if method not in _reference_labels:
        good = valid_model(method)
        path = os.path.join(scratch, "reference-%s-%d.svrf" % (method, os.getpid()))
        open(path, "wb").write(good)
        scene = SyntheticScene(Scene="Alphabet", Dimensions=[12, 12, 12])
        features = IntensityFeatures(Input=scene, Method=method)
        apply = ApplyForest(Input=features, ModelFileName=path)
        output, errors, _ = run_proxy(apply)
        labels = vtk_to_numpy(output.GetPointData().GetArray("Label")).copy()
        Delete(apply)
        _reference_labels[method] = (features, labels)
    return _reference_labels[method]


def run_corrupt_model(case, data, source, inputs, checks):
    import random
    problems, refusal = checks["problems"], checks.setdefault("refusal_problems", [])
    features, labels = reference_features(case["method"])
    r = random.Random(case["damage_seed"])
    model = bytearray(valid_model(case["method"]))
    damage = case["damage"]
    if damage in ("flip", "flips"):
        for _ in range(1 if damage == "flip" else r.randrange(2, 9)):
            model[r.randrange(len(model))] ^= r.randrange(1, 256)
        what = damage
    elif damage == "truncate":
        cut = r.randrange(len(model))
        model = model[:cut]
        what = "cut at byte %d" % cut
    else:
        model += bytes(r.getrandbits(8) for _ in range(r.choice([1, 100])))
        what = "appended bytes"
    path = os.path.join(scratch, "damaged-%d-%d.svrf" % (os.getpid(), case["id"]))
    open(path, "wb").write(bytes(model))
    proxy = keep_made(ApplyForest(Input=features, ModelFileName=path))
    output, errors, warnings = run_proxy(proxy)
    os.remove(path)
    if errors:
        if path not in " ".join(errors):
            refusal.append("a damaged model (%s) refused without naming its file" % what)
    elif output is not None:
        got = output.GetPointData().GetArray("Label")
        if got is None:
            problems.append("a damaged model (%s) gave no labels and no error" % what)
        else:
            changed = int(np.sum(vtk_to_numpy(got) != labels))
            if changed:
                problems.append("a damaged model (%s) loaded and changed %d of %d labels" % (what, changed, labels.size))
    return finish(case, output, errors, warnings, checks, {})


SECOND_AUDIT_RUNNERS = {"oblique": run_oblique, "class_names": run_class_names, "far_strokes": run_far_strokes,
                        "extreme": run_extreme, "thin": run_thin, "corrupt_model": run_corrupt_model}


# -- main loop ----------------------------------------------------------------------------------

cases = json.load(open(batch_path))
for case in cases:
    emit({"id": case["id"], "state": "start"})
    began = time.time()
    try:
        outcome, detail = run_case(case)
    except Refused as e:
        outcome, detail = "error", str(e)[:600]
    except Exception:
        outcome, detail = "violation", "Python exception: " + traceback.format_exc()[-800:]
    seconds = time.time() - began
    delete_made()
    emit({"id": case["id"], "state": "done", "outcome": outcome, "detail": detail, "seconds": round(seconds, 3)})
report.close()
os._exit(0)  # skip ParaView's slow clean-up of hundreds of proxies
