#!/usr/bin/python3
"""job.schema.json gives the spec layer's verdict on each case of agreement_cases.json.

Each case is a merge patch of schema/examples/quick.json with the spec layer's verdict (checked on
the C++ side by test_schema_agreement.cpp). The schema must accept exactly the valid cases; a case
marked schema_gap is a rule the schema cannot state, so the schema must accept it: if it ever
refuses one, the schema grew stricter and the gap list (and job.schema.json's description) should
say so. A refusal must point at the spec layer's path or an ancestor of it, or at the case's
"schema_path" for a cross-field rule.

Usage: schema_agrees_with_spec.py SOURCE_DIR
"""
import json
import pathlib
import sys

from schema_check import Score, compile_schema, fails_where_expected, merge_patch, pointer, schema_error


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    source = pathlib.Path(sys.argv[1])
    score = Score()
    job_schema = compile_schema(source / "schema/job.schema.json")
    quick = json.loads((source / "schema/examples/quick.json").read_text())
    cases = json.loads((source / "tests/schema/agreement_cases.json").read_text())["cases"]
    for case in cases:
        e = schema_error(job_schema, merge_patch(quick, case["patch"]))
        schema_accepts = case["valid"] or case.get("schema_gap", False)
        where = "" if e is None else f" (fails at {pointer(e) or '/'}: {e.message})"
        if schema_accepts:
            what = "accepts it (daemon-only rule)" if case.get("schema_gap") else "accepts it"
            score.check(e is None, f"{case['name']}: the schema {what}{where}")
        else:
            ok = e is not None and fails_where_expected(e, case["path"], case.get("schema_path"))
            score.check(ok, f"{case['name']}: the schema refuses it where the spec layer does, at {case['path']}{where}")
    return score.exit_code()


if __name__ == "__main__":
    sys.exit(main())
