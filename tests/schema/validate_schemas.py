#!/usr/bin/python3
"""The JSON Schemas in schema/ say what ghostflowd accepts and returns; this checks that they do.

- every valid example job (schema/examples/*.json) validates against job.schema.json;
- every invalid one (schema/examples/invalid/NAME.json) fails it, and fails where its sidecar
  NAME.expect.json says: at "path" (the spec layer's error path) or an ancestor of it, or at
  "schema_path" where the schema states a cross-field rule on the other field;
- the result that `ghostflowd run` prints validates against result.schema.json, and its normalised
  spec against job.schema.json, for a plain job, a job asking for every output, and a job that
  blows up numerically (a failed result); so does the daemon's result of a job cancelled while
  queued (built here in the daemon's shape: it has no run to report).

Usage: validate_schemas.py SOURCE_DIR GHOSTFLOWD
Runs with Debian's /usr/bin/python3 and python3-fastjsonschema (drafts 4/6/7: the schemas keep to
the part of 2020-12 that draft-07 reads the same way).
"""
import copy
import json
import pathlib
import subprocess
import sys
import tempfile

from schema_check import Score, compile_schema, fails_where_expected, pointer, schema_error

score = Score()
check = score.check


def check_examples(examples, job_schema):
    valid = sorted(examples.glob("*.json"))
    check(len(valid) >= 6, f"{len(valid)} valid examples found")
    for f in valid:
        e = schema_error(job_schema, json.loads(f.read_text()))
        check(e is None, f"{f.name} validates" + ("" if e is None else f": fails at {pointer(e) or '/'}: {e.message}"))

    invalid = sorted(p for p in (examples / "invalid").glob("*.json") if not p.name.endswith(".expect.json"))
    check(len(invalid) >= 8, f"{len(invalid)} invalid examples found")
    for f in invalid:
        expect_file = f.with_name(f.stem + ".expect.json")
        if not expect_file.exists():
            check(False, f"{f.name} has no {expect_file.name}")
            continue
        expect = json.loads(expect_file.read_text())
        e = schema_error(job_schema, json.loads(f.read_text()))
        if e is None:
            check(False, f"invalid/{f.name} should fail the schema (expected at {expect['path']})")
        else:
            ok = fails_where_expected(e, expect["path"], expect.get("schema_path"))
            check(ok, f"invalid/{f.name} fails at {pointer(e) or '/'} ({e.rule}: {e.message}); spec layer: {expect['path']}")


def run_ghostflowd(ghostflowd, job, workdir):
    job_file = workdir / (job["name"] + ".json")
    job_file.write_text(json.dumps(job))
    proc = subprocess.run([ghostflowd, "run", str(job_file), "--output-dir", str(workdir)],
                          capture_output=True, text=True, timeout=300)
    return proc.returncode, proc.stdout, proc.stderr


def check_results(source, ghostflowd, job_schema, result_schema):
    quick = json.loads((source / "schema/examples/quick.json").read_text())
    everything = copy.deepcopy(quick)
    everything["name"] = "every-output"
    everything["outputs"] = {"every": 0.01, "series": ["taylor", "inclination", "area", "volume", "element_area", "energy"],
                             "reference": "linear_theory", "histograms": {"times": [0.1, 0.2]},
                             "profiles": {"times": [0, 0.2]}, "snapshots": {"times": [0.2]}, "tank_treading": True}
    # A stiff membrane and a step ten times too long: the stability watch stops it in a few steps.
    blowup = copy.deepcopy(quick)
    blowup.update(name="blow-up", time={"dt": 0.05, "end": 2})
    blowup["capsule"]["membrane"]["G"] = 0.0005
    blowup["outputs"] = {"every": 0.05, "series": ["taylor"]}

    # Two capsules, one with bending: the capsules array and the per-capsule outputs.
    pair = {"name": "pair", "capsules": [copy.deepcopy(quick["capsule"]), copy.deepcopy(quick["capsule"])],
            "domain": {"box": 8.0, "grid": 32}, "time": {"dt": 0.004, "end": 0.04},
            "outputs": {"every": 0.02, "series": ["taylor", "centroid", "energy"], "histograms": {"times": [0.04]},
                        "profiles": {"times": [0.04]}, "tank_treading": True}}
    pair["capsules"][0]["center"] = [-2, 0, 0]
    pair["capsules"][1]["center"] = [2, 0, 0]
    pair["capsules"][1]["membrane"]["bending"] = {"modulus": 0.01}

    with tempfile.TemporaryDirectory() as tmp:
        for job, want_rc, want_status in [(quick, 0, "succeeded"), (everything, 0, "succeeded"), (blowup, 1, "failed"),
                                          (pair, 0, "succeeded")]:
            rc, out, err = run_ghostflowd(ghostflowd, job, pathlib.Path(tmp))
            check(rc == want_rc, f"ghostflowd run {job['name']} exits {rc} (want {want_rc})" + ("" if rc == want_rc else ": " + err[-500:]))
            try:
                result = json.loads(out)
            except json.JSONDecodeError:
                check(False, f"ghostflowd run {job['name']} prints JSON")
                continue
            check(result.get("status") == want_status, f"{job['name']}: status {result.get('status')}")
            e = schema_error(result_schema, result)
            check(e is None, f"{job['name']}: result ({', '.join(sorted(result))}) validates against result.schema.json"
                  + ("" if e is None else f": fails at {pointer(e) or '/'}: {e.message}"))
            e = schema_error(job_schema, result.get("spec"))
            check(e is None, f"{job['name']}: normalised spec validates against job.schema.json"
                  + ("" if e is None else f": fails at {pointer(e) or '/'}: {e.message}"))
            if job is quick:
                check_cancelled_before_start(result, result_schema)
            if job is pair:
                check(len(result.get("capsules", [])) == 2 and "bending_energy" in result["capsules"][1].get("series", {}),
                      "pair: a capsules array, capsule 1 with its bending energy")


def check_cancelled_before_start(quick_result, result_schema):
    """What the daemon stores for a job cancelled while queued: no run, so no runtime or mesh."""
    cancelled = {"id": "1", "status": "cancelled", "spec": quick_result["spec"],
                 "error": {"code": "cancelled", "message": "cancelled before it started"}}
    e = schema_error(result_schema, cancelled)
    check(e is None, "a job cancelled before it started has a valid result"
          + ("" if e is None else f": fails at {pointer(e) or '/'}: {e.message}"))
    del cancelled["error"]
    check(schema_error(result_schema, cancelled) is not None, "a cancelled result without its error is refused")
    succeeded = dict(quick_result)
    del succeeded["runtime"]
    check(schema_error(result_schema, succeeded) is not None, "a succeeded result without runtime is refused")


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    source, ghostflowd = pathlib.Path(sys.argv[1]), sys.argv[2]
    job_schema = compile_schema(source / "schema/job.schema.json")
    result_schema = compile_schema(source / "schema/result.schema.json")
    check_examples(source / "schema/examples", job_schema)
    check_results(source, ghostflowd, job_schema, result_schema)
    return score.exit_code()


if __name__ == "__main__":
    sys.exit(main())
