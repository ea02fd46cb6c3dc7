#!/usr/bin/env bash
# Builds every FMU binary and packages target/fmu/<modelIdentifier>.fmu.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --workspace
cargo run --release --quiet --bin package
