#!/usr/bin/env bash
# Runs its arguments with a Python 3 that has matplotlib: python3 on PATH, else the system's
# /usr/bin/python3 (where Debian's python3-matplotlib installs; a pyenv or venv python3 earlier on
# PATH may lack it), else plain python3 (the callers then write their output without charts, and
# say so).
set -euo pipefail
for candidate in python3 /usr/bin/python3; do
  if command -v "$candidate" >/dev/null 2>&1 && "$candidate" -c 'import matplotlib' >/dev/null 2>&1; then
    exec "$candidate" "$@"
  fi
done
echo "python-with-matplotlib: no python3 with matplotlib found (apt-get install python3-matplotlib); charts will be missing" >&2
exec python3 "$@"
