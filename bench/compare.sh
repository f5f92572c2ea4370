#!/usr/bin/env bash
# Prints every figure of two bench/all.sh files side by side with the ratio NEW/OLD.
# Usage: bench/compare.sh OLD.json NEW.json
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: bench/compare.sh OLD.json NEW.json" >&2; exit 2; }
exec python3 "$(dirname "$0")/figures.py" compare "$1" "$2"
