#!/usr/bin/env bash
# Every test: formatting and lints, Rust unit and integration tests (loading the packaged FMUs
# through the `fmi` crate), and the fmpy-based Python tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --python
bash scripts/build.sh
cargo fmt --all -- --check
cargo clippy --release --workspace --all-targets -- -D warnings
cargo test --release --workspace
.venv/bin/python -m pytest -q python/tests
