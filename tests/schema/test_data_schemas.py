"""The JSON Schemas of the data files (data/*.schema.json) against the files they describe.

Every shipped data file (data/*.json, data/lattice/*.json) and every example feature-point file
(examples/models/*.fp.json) must validate against its schema; a failure names the file, the JSON
path of the value and what the schema wanted. A known-bad fixture (tests/schema/bad/) must not
validate, at the paths of its typos. The schemas refer to each other by their "$id" (sfae:common,
...), resolved here from the files themselves. The FAP names of sfae:common must be those of the
C++ tables (filters/core/sfaeMpeg4Tables.cpp), so the two cannot drift apart.

Needs Debian's python3-jsonschema (scripts/setup.sh installs it): without it this test fails.
"""
import json
import os
import pathlib
import re
import unittest

try:
    import jsonschema
except ImportError as e:  # a failure, never a skip: the schemas would go unchecked
    raise ImportError("python3-jsonschema is not installed: run scripts/setup.sh "
                      "(apt-get install python3-jsonschema)") from e

ROOT = pathlib.Path(os.environ.get("SFAE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA = ROOT / "data"


def schema_of(path):
    """The schema file that describes the data file `path`."""
    if path.name.endswith(".fp.json"):
        return DATA / "feature-points.schema.json"
    return DATA / (path.name[: -len(".json")] + ".schema.json")


def described_files():
    """(data file, schema file) for every file a schema must describe."""
    files = [p for p in sorted(DATA.glob("*.json")) if not p.name.endswith(".schema.json")]
    files += sorted((DATA / "lattice").glob("*.json"))
    files += sorted((ROOT / "examples" / "models").glob("*.fp.json"))
    return [(f, schema_of(f)) for f in files]


def load_schemas():
    """Every schema by its $id."""
    store = {}
    for p in sorted(DATA.glob("*.schema.json")):
        schema = json.loads(p.read_text())
        store[schema["$id"]] = schema
    return store


def problems(document, schema, store):
    """'PATH: MESSAGE' for every way `document` fails `schema`, the deepest cause of each."""
    resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
    validator = jsonschema.Draft202012Validator(schema, resolver=resolver)
    out = []
    for error in sorted(validator.iter_errors(document), key=lambda e: list(map(str, e.path))):
        cause = jsonschema.exceptions.best_match([error])
        message = cause.message
        # Messages start with the value itself: a whole object would bury the point.
        shown = repr(cause.instance)
        if len(shown) > 60 and message.startswith(shown):
            message = shown[:57] + "..." + message[len(shown):]
        out.append(f"{cause.json_path}: {message}")
    return out


class DataSchemas(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.store = load_schemas()

    def test_every_schema_is_a_valid_draft_2020_12_schema(self):
        for schema_id, schema in self.store.items():
            with self.subTest(schema=schema_id):
                jsonschema.Draft202012Validator.check_schema(schema)

    def test_every_shipped_and_example_file_validates(self):
        failures = []
        for path, schema_path in described_files():
            rel = path.relative_to(ROOT)
            if not schema_path.exists():
                failures.append(f"{rel}: no schema ({schema_path.relative_to(ROOT)} is missing)")
                continue
            schema = json.loads(schema_path.read_text())
            for p in problems(json.loads(path.read_text()), schema, self.store):
                failures.append(f"{rel}: {p}")
        self.assertEqual(failures, [], "\n" + "\n".join(failures))

    def test_a_known_bad_file_does_not_validate_and_says_where(self):
        bad = pathlib.Path(__file__).resolve().parent / "bad" / "rigid.json"
        found = problems(json.loads(bad.read_text()), self.store["sfae:rigid"], self.store)
        paths = [p.split(":", 1)[0] for p in found]
        self.assertEqual(sorted(paths), ["$.eyes.unit", "$.jaw", "$.tongue.roll"], "\n".join(found))
        self.assertIn("smoothing_iteratons", "\n".join(found))

    def test_the_fap_names_are_those_of_the_tables(self):
        tables = (ROOT / "filters" / "core" / "sfaeMpeg4Tables.cpp").read_text()
        fap_block = tables[tables.index("kFaps = {{"): tables.index("kFeaturePoints = {{")]
        names = re.findall(r'(?:make\(|\{)\d+, "([a-z_0-9]+)",', fap_block)
        self.assertEqual(len(names), 68)
        self.assertEqual(self.store["sfae:common"]["$defs"]["fapName"]["enum"], names)
        pattern = re.compile(self.store["sfae:common"]["$defs"]["featurePoint"]["pattern"])
        codes = re.findall(r"\{(\d{3,4}), \"", tables[tables.index("kFeaturePoints = {{"):])[:84]
        for code in codes:
            name = f"{int(code) // 100}.{int(code) % 100}"
            self.assertTrue(pattern.search(name), name)
        for name in ["1.1", "2.15", "12.1", "2.", "x"]:
            self.assertFalse(pattern.search(name), name)


if __name__ == "__main__":
    unittest.main()
