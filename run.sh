#!/bin/sh
# run.sh TARGET [VAR=VALUE ...] — the README's two commands on a fresh Debian
# machine: installs make and a C compiler with apt-get if they are missing
# (as root), then runs `make TARGET ...`. `make test` installs the test tools
# itself (tools/deps.sh test).
#   sh run.sh reproduce     the main job
#   sh run.sh test          every test; ends "N passed, N failed"
cd "$(dirname "$0")" || exit 1
sh tools/deps.sh build || exit 1
exec make "$@"
