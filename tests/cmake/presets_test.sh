#!/usr/bin/env bash
# CMakePresets.json: cmake reads it, and the sanitize and fuzz presets set exactly the
# -D options (and the compilers) of the configure lines of .ci/sanitize and .ci/fuzz, so
# that `cmake --preset sanitize` builds what CI builds. Fails naming the preset and the
# option that differs.
set -euo pipefail
source_dir="$1"
cd "$source_dir"
cmake --list-presets=all >/dev/null
/usr/bin/python3 - <<'PY'
import json, re, shlex, sys
presets = {p["name"]: p for p in json.load(open("CMakePresets.json"))["configurePresets"]}
for name, script in (("sanitize", ".ci/sanitize"), ("fuzz", ".ci/fuzz")):
    text = open(script).read()
    line = re.search(r"^CC=clang CXX=clang\+\+ cmake -S \. .*?>/dev/null$", text, re.S | re.M)
    if not line:
        sys.exit(f"{script}: no configure line found")
    words = shlex.split(line.group(0).replace("\\\n", " "))
    ci = dict(w[2:].split("=", 1) for w in words if w.startswith("-D"))
    ci.update(CMAKE_C_COMPILER="clang", CMAKE_CXX_COMPILER="clang++")
    preset = presets[name]["cacheVariables"]
    if ci != preset:
        diff = sorted(set(ci.items()) ^ set(preset.items()))
        sys.exit(f"CMakePresets.json {name} differs from {script}: {diff}")
print("presets: sanitize and fuzz match .ci")
PY
