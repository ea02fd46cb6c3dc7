#!/usr/bin/env bash
# The main job: build every FMU and run the demonstration through a real FMI importer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
cargo run --release --quiet --bin demo
