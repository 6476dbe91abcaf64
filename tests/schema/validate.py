#!/usr/bin/python3
"""Checks ArmTune's JSON outputs against the schemas of docs/schemas (Debian's python3-jsonschema).

  validate.py SCHEMA_DIR                      every schema is a valid draft 2020-12 schema and
                                              gives every number a "unit"
  validate.py SCHEMA_DIR ID FILE [CSV]        FILE validates against the schema urn:armtune:schema:ID;
                                              with CSV (the design CSV), its rows hold exactly
                                              FILE's values, each at its path, with the unit
                                              the schema gives

Exit status 0 when all holds, 1 with one line per problem, 77 when jsonschema is missing.
"""
import csv
import json
import pathlib
import sys

try:
    import jsonschema
except ImportError:
    print("validate.py: no module jsonschema (apt-get install python3-jsonschema)")
    sys.exit(77)


def load_store(folder):
    store = {}
    for path in sorted(pathlib.Path(folder).glob("*.schema.json")):
        schema = json.loads(path.read_text())
        store[schema["$id"]] = schema
    return store


def expand(schema, root, store):
    """The schemas that `schema` stands for: its $ref followed, each oneOf/anyOf/allOf branch."""
    out = []
    if "$ref" in schema:
        ref = schema["$ref"]
        # "#/a/b" within this schema, "urn:...#/a/b" within another, "urn:..." a whole one.
        document, _, pointer = ref.partition("#")
        base = store[document] if document else root
        target = base
        for part in pointer.lstrip("/").split("/") if pointer else []:
            target = target[part]
        out += expand(target, base, store)
    for key in ("oneOf", "anyOf", "allOf"):
        for branch in schema.get(key, []):
            out += expand(branch, root, store)
    if not out or "type" in schema or "properties" in schema:
        out.append((schema, root))
    return out


def types(schema):
    t = schema.get("type", [])
    return t if isinstance(t, list) else [t]


def unit_problems(schema, where, problems):
    if isinstance(schema, dict):
        if ("number" in types(schema) or "integer" in types(schema)) and not (
            isinstance(schema.get("unit"), str) and schema["unit"]
        ):
            problems.append(where + ": a number without a unit")
        for key, value in schema.items():
            if key in ("enum", "const", "examples", "default"):
                continue
            unit_problems(value, where + "/" + key, problems)
    elif isinstance(schema, list):
        for i, value in enumerate(schema):
            unit_problems(value, where + "/" + str(i), problems)


def schemas_at(schema, parts, store):
    current = expand(schema, schema, store)
    for part in parts:
        following = []
        for s, root in current:
            if part.isdigit() and "prefixItems" in s and int(part) < len(s["prefixItems"]):
                following += expand(s["prefixItems"][int(part)], root, store)
            elif part.isdigit() and isinstance(s.get("items"), dict):
                following += expand(s["items"], root, store)
            elif part in s.get("properties", {}):
                following += expand(s["properties"][part], root, store)
        current = following
    return [s for s, _ in current]


def value_at(document, parts):
    for part in parts:
        document = document[int(part)] if isinstance(document, list) else document[part]
    return document


# The unit of a requirement's bound ("$kind" in the design file's schema), by its kind.
REQUIREMENT_UNITS = {"settling": "s", "rise": "s", "overshoot": "%", "steady-error": "rad",
                     "peak-torque": "N m", "recovery": "s", "gain-margin": "1",
                     "phase-margin": "deg", "delay-margin": "s", "sensitivity-peak": "1"}


def kind_unit(document, parts):
    """The unit of the bound at `parts`: its requirement's kind's, T for a delay margin in samples."""
    requirement = value_at(document, parts[:-1])
    if requirement.get("kind") == "delay-margin" and requirement.get("inSamples"):
        return "T"
    return REQUIREMENT_UNITS.get(requirement.get("kind", "settling"), "?")


def scalars(document, prefix=""):
    if isinstance(document, (dict, list)) and not document:
        yield prefix, document
    elif isinstance(document, dict):
        for key, value in document.items():
            yield from scalars(value, prefix + "." + key if prefix else key)
    elif isinstance(document, list):
        for i, value in enumerate(document):
            yield from scalars(value, prefix + "." + str(i))
    else:
        yield prefix, document


def check_csv(schema, document, csv_path, store, problems):
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    if rows[0] != ["section", "quantity", "value", "unit"]:
        problems.append(csv_path + ": header " + ",".join(rows[0]))
    seen = {}
    for row in rows[1:]:
        section, quantity, text, unit = row
        path = section + "." + quantity if quantity else section
        parts = path.split(".")
        try:
            value = value_at(document, parts)
        except (KeyError, IndexError, ValueError):
            problems.append(path + ": in the CSV, not in the JSON")
            continue
        seen[path] = True
        if value is None:
            same = text == ""
        elif isinstance(value, bool):
            same = text == ("true" if value else "false")
        elif isinstance(value, (int, float)):
            same = text != "" and float(text) == value
        elif isinstance(value, (dict, list)):
            same = not value and text == json.dumps(value)
        else:
            same = text == value
        if not same:
            problems.append("%s: CSV %r, JSON %r" % (path, text, value))
        if value is None or (isinstance(value, (int, float)) and not isinstance(value, bool)):
            units = {s["unit"] for s in schemas_at(schema, parts, store) if "unit" in s}
            units = {value_at(document, parts[:-1] + ["unit"]) if u == "$unit"
                     else kind_unit(document, parts) if u == "$kind" else u for u in units}
            units = {"1" if u == "fraction" else u for u in units}
            if units != {unit}:
                problems.append("%s: CSV unit %r, schema %r" % (path, unit, sorted(units)))
    for path, _ in scalars(document):
        if path not in seen:
            problems.append(path + ": in the JSON, not in the CSV")


def main(argv):
    store = load_store(argv[1])
    problems = []
    if len(argv) == 2:
        for schema_id, schema in store.items():
            jsonschema.Draft202012Validator.check_schema(schema)
            unit_problems(schema, schema_id, problems)
    else:
        schema = store["urn:armtune:schema:" + argv[2]]
        document = json.loads(pathlib.Path(argv[3]).read_text())
        resolver = jsonschema.RefResolver.from_schema(schema, store=store)
        validator = jsonschema.Draft202012Validator(schema, resolver=resolver)
        for error in validator.iter_errors(document):
            problems.append("%s: %s" % ("/".join(str(p) for p in error.absolute_path), error.message[:300]))
        if len(argv) > 4:
            check_csv(schema, document, argv[4], store, problems)
    for p in problems[:50]:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
