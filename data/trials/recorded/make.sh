#!/bin/sh
# Regenerates the stored SYNTHETIC recorded trials of data/trials/recorded/.
# usage: sh data/trials/recorded/make.sh LANDING OUTDIR
# Each line below is one trial: its file name, then the `landing synth` options.
# tests/sh/recorded.sh runs this into a scratch directory and requires every
# file to come out byte-identical to the stored copy, so a change to the model,
# the sensor model or the bus encoding shows up as a failed test; after a
# deliberate change, rerun this script into data/trials/recorded/ and commit.
set -eu
landing=$1
out=$2
mkdir -p "$out"
while read -r name opts; do
    case $name in ''|'#'*) continue ;; esac
    # shellcheck disable=SC2086  # opts is a word list on purpose
    (cd "$out" && "$landing" synth --out "$name.log" $opts >/dev/null)
done <<'LIST'
# the four vault landings, base model 3, nothing hidden
back-somersault   --trial back-somersault  --model 3 --seed 1
front-somersault  --trial front-somersault --model 3 --seed 2
handspring        --trial handspring       --model 3 --seed 3
tsukahara         --trial tsukahara        --model 3 --seed 4
# a shock-transmission delay through the mat of 7 ms (section 3.5.3)
back-somersault-delay7ms --trial back-somersault --model 3 --seed 6 --effect shock_delay=7
LIST
