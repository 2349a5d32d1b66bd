"""What the schema checks in tests/schema share: loading a schema, naming where it failed, and
keeping score. Runs under Debian's /usr/bin/python3 with python3-fastjsonschema."""
import copy
import json

import fastjsonschema


def compile_schema(path):
    # use_default=False: fastjsonschema otherwise writes defaults into the document it checks.
    return fastjsonschema.compile(json.loads(path.read_text()), use_default=False)


def pointer(error):
    """JSON pointer of a fastjsonschema error ("data.domain.grid" -> "/domain/grid")."""
    return "".join("/" + str(p) for p in error.path[1:])


def fails_where_expected(error, expected_path, schema_path=None):
    """The schema failed at the spec layer's path or one of its ancestors (an object that lacks a
    required key or holds an unknown one), or at `schema_path`, the other field of a cross-field
    rule (the spec layer names one field of the pair, the schema the other)."""
    at = pointer(error)
    return at == expected_path or expected_path.startswith(at + "/") or at == "" or at == schema_path


def schema_error(validate, document):
    """The validation error, or None when `document` is valid."""
    try:
        validate(document)
        return None
    except fastjsonschema.JsonSchemaException as e:
        return e


def merge_patch(target, patch):
    """RFC 7386 JSON merge patch, as nlohmann::json::merge_patch applies it on the C++ side."""
    if not isinstance(patch, dict):
        return copy.deepcopy(patch)
    out = copy.deepcopy(target) if isinstance(target, dict) else {}
    for key, value in patch.items():
        if value is None:
            out.pop(key, None)
        else:
            out[key] = merge_patch(out.get(key), value)
    return out


class Score:
    def __init__(self):
        self.failures = []

    def check(self, ok, message):
        print(("ok    " if ok else "FAIL  ") + message)
        if not ok:
            self.failures.append(message)

    def exit_code(self):
        print(f"{len(self.failures)} failure(s)")
        return 1 if self.failures else 0
