#!/usr/bin/env bash
# Makes (once) a Python venv under the build tree with the given pip packages and prints its
# python. Exits 77 (ctest: skipped) with a message when python3-venv or pip cannot install
# them (e.g. CI without access to the package index).
#   python_venv.sh BUILD_DIR PACKAGE...
set -uo pipefail
build=$1; shift
venv="$build/python-venv"
exec 9> "$build/python-venv.lock"
flock 9   # tests running in parallel share one venv
if [ ! -x "$venv/bin/python" ]; then
  if ! python3 -m venv "$venv" > "$build/python-venv.log" 2>&1; then
    echo "SKIP: python3 -m venv failed (install python3-venv); see $build/python-venv.log" >&2
    rm -rf "$venv"
    exit 77
  fi
fi
missing=()
for p in "$@"; do
  "$venv/bin/python" -c "import ${p%%[=<>]*}" 2>/dev/null || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if ! timeout 300 "$venv/bin/pip" install -q --disable-pip-version-check "${missing[@]}" \
      >> "$build/python-venv.log" 2>&1; then
    echo "SKIP: pip could not install ${missing[*]} (no package index?); see $build/python-venv.log" >&2
    exit 77
  fi
fi
echo "$venv/bin/python"
