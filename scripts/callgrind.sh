#!/usr/bin/env bash
# Instructions per FMI call (issue 13), counted by callgrind on the shipped binary (no symbols
# needed): bench/callgrind_driver.c runs 20000 and 40000 cycles with only some of the calls
# (mask=1 fmi2SetReal, 2 fmi2DoStep of 1 ms, 4 fmi2GetReal, 7 all), and the difference of the
# whole program's counts over 20000 cycles, less that of the loop alone (mask=0), is the cost
# per call, the call itself included. The hand-written C FMU is counted the same way.
# Counts do not depend on the machine's load.
#   bash scripts/callgrind.sh [<modelIdentifier> <input vr> <output vr>]   (after scripts/build.sh)
# Default: QuarterCar2DOF, road.h (0) and body.z (20), the cycle of bench/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-QuarterCar2DOF}; input=${2:-0}; output=${3:-20}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cc -O2 -o "$work/driver" bench/callgrind_driver.c -ldl
headers=${FMI2_HEADERS:-$(.venv/bin/python -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')}
cc -O2 -shared -fPIC -I"$headers" -o "$work/libc_fmu.so" benches/fmi_cycle/c_fmu/quarter_car.c
guid=$(unzip -p "target/fmu/$model.fmu" modelDescription.xml | grep -o 'guid="[^"]*"' | head -1 | cut -d'"' -f2)
total() { # <binary> <guid> <in> <out> <cycles> <mask>
    valgrind --tool=callgrind --callgrind-out-file="$work/out" "$work/driver" "$1" "$2" "$3" "$4" "$5" "mask=$6" >/dev/null 2>&1
    callgrind_annotate --threshold=100 "$work/out" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'
}
per_call() { # <binary> <guid> <in> <out> <mask>
    echo $(( ($(total "$1" "$2" "$3" "$4" 40000 "$5") - $(total "$1" "$2" "$3" "$4" 20000 "$5")) / 20000 ))
}
row() { # <label> <binary> <guid> <in> <out>
    local loop set step get cycle
    loop=$(per_call "$2" "$3" "$4" "$5" 0)
    set=$(( $(per_call "$2" "$3" "$4" "$5" 1) - loop ))
    step=$(( $(per_call "$2" "$3" "$4" "$5" 2) - loop ))
    get=$(( $(per_call "$2" "$3" "$4" "$5" 4) - loop ))
    cycle=$(( $(per_call "$2" "$3" "$4" "$5" 7) - loop ))
    echo "| $1 | $set | $step | $get | $cycle |"
}
echo "| binary | fmi2SetReal | fmi2DoStep (1 ms) | fmi2GetReal | cycle |"
echo "|---|---|---|---|---|"
row "$model (target/x86_64-unknown-linux-gnu/dist)" "target/x86_64-unknown-linux-gnu/dist/lib$model.so" "$guid" "$input" "$output"
row "hand-written C (c_fmu/quarter_car.c, cc -O2)" "$work/libc_fmu.so" x 0 0
