#!/usr/bin/env bash
# Quick start: install what is missing, build (Release), build the default scene into
# out/default.brk, render it to out/default.png and print a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
./ci/install.sh
./ci/build.sh
mkdir -p out
./build/app/bricklayer build scenes/default.json --out out/default.brk
./build/app/bricklayer render scenes/default.json --backend auto --out out/default.png
