#!/usr/bin/env python3
"""The module graph is the real one (issue #13): every library module (one folder of src/ancat/,
one CMake target) DEPENDS on exactly the ancat modules its sources include, the graph has no
cycle, and docs/adr/0002-module-order.md lists each module with those dependencies.
Usage: module_graph_test.py SOURCE_DIR"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
cmake = (root / "src/ancat/CMakeLists.txt").read_text()
failures = []

declared = {}
for match in re.finditer(r"ancat_module\((\w+)(.*?)\)\s*$", cmake, re.S | re.M):
    name, body = match.group(1), match.group(2)
    depends = body.split("DEPENDS", 1)[1] if "DEPENDS" in body else ""
    modules = set(re.findall(r"ancat::(\w+)", depends))
    declared.setdefault(name, set()).update(modules)  # campaign_mpi is declared twice (with/without MPI)


def folder_of(module):
    return root / "src/ancat" / ("campaign/mpi" if module == "campaign_mpi" else module)


def includes_of(module):
    found = set()
    folder = folder_of(module)
    for path in folder.iterdir():
        if path.suffix not in (".cpp", ".hpp", ".in") or path.stem.endswith("_test"):
            continue
        for target in re.findall(r'#include "ancat/([\w/]+)/\w+\.hpp"', path.read_text()):
            other = "campaign_mpi" if target == "campaign/mpi" else target
            if other != module:
                found.add(other)
    return found


for module, depends in sorted(declared.items()):
    actual = includes_of(module)
    if actual != depends:
        failures.append(f"{module}: DEPENDS {sorted(depends)} but includes {sorted(actual)}")

# No cycles (depth-first search over the declared graph).
state = {}


def visit(module, path):
    if state.get(module) == "open":
        failures.append("cycle: " + " -> ".join(path + [module]))
        return
    if state.get(module) == "done":
        return
    state[module] = "open"
    for other in sorted(declared.get(module, ())):
        visit(other, path + [module])
    state[module] = "done"


for module in sorted(declared):
    visit(module, [])

# The ADR's table: "| module | dependencies |" rows.
adr = (root / "docs/adr/0002-module-order.md").read_text()
rows = dict(re.findall(r"^\| `(\w+)` \| ([^|]*)\|", adr, re.M))
for module, depends in sorted(declared.items()):
    if module not in rows:
        failures.append(f"ADR 0002 has no row for {module}")
        continue
    listed = set(re.findall(r"`(\w+)`", rows[module]))
    if listed != depends:
        failures.append(f"ADR 0002 lists {module} -> {sorted(listed)}, CMake says {sorted(depends)}")
for module in rows:
    if module not in declared:
        failures.append(f"ADR 0002 lists {module}, which is no module")

for f in failures:
    print("FAIL", f)
print(f"{len(declared)} modules checked; {len(failures)} problem(s)")
sys.exit(1 if failures else 0)
