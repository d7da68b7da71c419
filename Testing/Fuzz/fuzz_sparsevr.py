#!/usr/bin/env python3
"""Fuzz harness of the SparseVR plugin: random volumes, seed volumes, property values inside and
outside their domains, corrupt model and dictionary files, for every SparseVR proxy; oblique grids,
colliding and non-ASCII class names, far and huge strokes, extreme values, thin volumes and damaged
model files (the second audit's kinds, fuzz_cases.SECOND_AUDIT; choose with --kinds). Every case
must end in a result or a clear error of SparseVR's own: never a crash, a hang, an unclear
message or a result computed from a label array nobody named (see fuzz_worker.py).

    Scripts/fuzz.sh --cases 10000            (builds first, runs under a private X display)
    python3 Testing/Fuzz/fuzz_sparsevr.py --plugin build/.../SparseVR.so --cases 200 --seed 1

Cases run in pvbatch processes, --batch cases per process (start-up costs about 3 s); a batch
whose process dies or overruns its time is re-run case by case to tell the case that crashed or
hung from the others. Exit status 0 when no case failed. --report writes every case's outcome.
"""

import argparse
import collections
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fuzz_cases  # noqa: E402


def run_batch(cases, args, scratch, timeout):
    """Runs cases in one pvbatch; returns ({id: record}, the id started but not done, status)."""
    batch_path = os.path.join(scratch, "batch-%d.json" % cases[0]["id"])
    report_path = os.path.join(scratch, "report-%d.jsonl" % cases[0]["id"])
    json.dump(cases, open(batch_path, "w"))
    if os.path.exists(report_path):
        os.remove(report_path)
    env = dict(os.environ)
    env["PYTHONPATH"] = HERE + os.pathsep + os.path.join(HERE, "..", "Python") + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("OMP_NUM_THREADS", "1")
    command = [args.pvbatch, "--dr", os.path.join(HERE, "fuzz_worker.py"), args.plugin, batch_path, report_path,
               scratch]
    status = "ok"
    try:
        proc = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
        if proc.returncode != 0:
            status = "crash (exit %d): %s" % (proc.returncode, proc.stdout.decode(errors="replace")[-600:])
    except subprocess.TimeoutExpired:
        status = "hang (over %.0f s)" % timeout
    done, started = {}, None
    if os.path.exists(report_path):
        for line in open(report_path):
            try:
                record = json.loads(line)
            except ValueError:
                continue
            if record["state"] == "start":
                started = record["id"]
            else:
                done[record["id"]] = record
                started = None
    return done, started, status


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True, help="the built SparseVR.so")
    parser.add_argument("--pvbatch", default=shutil.which("pvbatch") or "pvbatch")
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--first", type=int, default=0, help="index of the first case")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--batch", type=int, default=100, help="cases per pvbatch process")
    parser.add_argument("--jobs", type=int, default=1, help="pvbatch processes at once")
    parser.add_argument("--case-timeout", type=float, default=60.0, help="seconds one case may take")
    parser.add_argument("--report", help="write every case's outcome here (JSON lines)")
    parser.add_argument("--only", type=int, nargs="*", help="run just these case indices")
    parser.add_argument("--kinds", help="comma-separated kinds to draw cases from (default: all of %s); the same "
                        "--kinds, --seed and index give the same case" % ",".join(fuzz_cases.KIND_NAMES))
    parser.add_argument("--slow", type=float, default=10.0,
                        help="a case that takes longer (seconds, as the worker measures it) fails as slow; 0: off")
    args = parser.parse_args()

    kinds = None
    if args.kinds:
        kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
        unknown = [k for k in kinds if k not in fuzz_cases.KIND_NAMES]
        if unknown or not kinds:
            parser.error("unknown kinds %s; the kinds are %s" % (unknown, ",".join(fuzz_cases.KIND_NAMES)))
    indices = args.only if args.only else list(range(args.first, args.first + args.cases))
    cases = [fuzz_cases.generate(args.seed, i, kinds) for i in indices]
    batches = [cases[i:i + args.batch] for i in range(0, len(cases), args.batch)]
    scratch = tempfile.mkdtemp(prefix="sparsevr-fuzz-")
    start = time.time()
    results = {}
    failures = []

    def settle(batch):
        """Runs a batch; when its process dies or overruns, the case it was running runs alone
        (to tell a crash or hang of that case from one of the process) and the cases after it
        run as a new batch."""
        while batch:
            timeout = 20.0 + args.case_timeout * len(batch) / 4.0
            done, started, status = run_batch(batch, args, scratch, timeout)
            results.update(done)
            rest = [c for c in batch if c["id"] not in done]
            if not rest:
                return
            suspect = next((c for c in rest if c["id"] == started), rest[0])
            alone, _, alone_status = run_batch([suspect], args, scratch, 20.0 + args.case_timeout)
            if suspect["id"] in alone:
                results.update(alone)
            else:
                results[suspect["id"]] = {"id": suspect["id"], "outcome": alone_status.split(" ")[0],
                                          "detail": alone_status}
            batch = [c for c in rest if c["id"] != suspect["id"]]

    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for n, _ in enumerate(pool.map(settle, batches)):
            if len(batches) > 1:
                print("batch %d/%d done, %.0f s" % (n + 1, len(batches), time.time() - start), flush=True)

    counts = collections.Counter()
    per_kind = collections.defaultdict(collections.Counter)
    by_id = {c["id"]: c for c in cases}
    for case_id, record in sorted(results.items()):
        outcome = record["outcome"]
        if outcome in ("result", "error") and args.slow > 0 and record.get("seconds", 0.0) > args.slow:
            outcome = "slow"
            record = dict(record, outcome=outcome, detail="%.1f s (over --slow %g): %s" % (
                record["seconds"], args.slow, record.get("detail", "")))
            results[case_id] = record
        counts[outcome] += 1
        per_kind[by_id[case_id]["kind"]][outcome] += 1
        if outcome not in ("result", "error"):
            failures.append((case_id, by_id[case_id]["kind"], outcome, record.get("detail", "")))
    elapsed = time.time() - start
    if args.report:
        with open(args.report, "w") as out:
            for case_id, record in sorted(results.items()):
                out.write(json.dumps(dict(record, kind=by_id[case_id]["kind"])) + "\n")
    print("fuzz: %d cases in %.0f s (seed %d): %s" % (len(results), elapsed, args.seed,
                                                      ", ".join("%d %s" % (v, k) for k, v in sorted(counts.items()))))
    for kind, c in sorted(per_kind.items()):
        print("  %-18s %s" % (kind, ", ".join("%d %s" % (v, k) for k, v in sorted(c.items()))))
    timed = sorted((r.get("seconds", 0.0), i) for i, r in results.items())
    if timed:
        print("slowest cases: %s" % ", ".join("%d (%s) %.1f s" % (i, by_id[i]["kind"], t) for t, i in timed[::-1][:3]))
    for case_id, kind, outcome, detail in failures:
        rerun = "--seed %d%s --only %d" % (args.seed, " --kinds " + ",".join(kinds) if kinds else "", case_id)
        print("FAILED case %d (%s, rerun: %s): %s: %s" % (case_id, kind, rerun, outcome, detail[:500]))
    shutil.rmtree(scratch, ignore_errors=True)
    passed = len(results) - len(failures)
    print("%d passed, %d failed" % (passed, len(failures)))
    return 0 if not failures and len(results) == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
