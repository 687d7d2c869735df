#!/usr/bin/env python3
"""Validates YAML files (scenario, sweep, policy) against their JSON Schema.

usage: validate.py SCHEMA [--expect-invalid] FILE...

Without --expect-invalid every file must be valid; with it every file must be rejected
(invalid YAML counts as rejected). Prints one line per file and exits 1 on any surprise.
"""
import json
import re
import sys

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML's safe loader with YAML 1.2's floats: '1e-3' is a number, as pilco reads it
    (YAML 1.1, PyYAML's default, wants a dot in the mantissa and reads '1e-3' as text)."""


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$"),
    list("-+0123456789."),
)


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    expect_invalid = argv[2] == "--expect-invalid"
    files = argv[3:] if expect_invalid else argv[2:]
    if not files:
        print("no files given", file=sys.stderr)
        return 2
    surprises = 0
    for path in files:
        try:
            with open(path, encoding="utf-8") as f:
                document = yaml.load(f, Loader=Yaml12Loader)
            errors = sorted(validator.iter_errors(document), key=lambda e: list(e.path))
        except yaml.YAMLError as e:
            errors = [e]
        if errors:
            first = errors[0]
            where = "/".join(str(p) for p in getattr(first, "path", []))
            message = getattr(first, "message", str(first)).splitlines()[0]
            print(f"{'ok (rejected)' if expect_invalid else 'INVALID'}: {path}: {where}: {message[:200]}")
            surprises += 0 if expect_invalid else 1
        else:
            print(f"{'ACCEPTED' if expect_invalid else 'ok'}: {path}")
            surprises += 1 if expect_invalid else 0
    return 1 if surprises else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
