# tools/vcan/hog.sh — sourced: start_hogs N starts N busy loops on this
# machine at the caller's priority and stops them when the caller exits, so
# that a suite shows it holds on a loaded machine (issue 15: a timed replay
# failed 1 run in 40 on a busy machine and 0 in 40 idle). The steps that
# keep a pace judge it against the emulator's measured speed, and the live
# rig judges what it did against what it received, not against the wall
# clock. $1 of start_hogs names the suite in the line it prints.
HOG_PIDS=""
stop_hogs() {
    for p in $HOG_PIDS; do kill "$p" 2>/dev/null; done
    HOG_PIDS=""
}
start_hogs() { # start_hogs SUITE N
    trap stop_hogs EXIT INT TERM
    i=0
    while [ "$i" -lt "${2:-0}" ]; do
        sh -c 'while :; do :; done' &
        HOG_PIDS="$HOG_PIDS $!"
        i=$((i + 1))
    done
    [ -n "$HOG_PIDS" ] && echo "$1: $2 CPU hog(s) running (pids$HOG_PIDS) for the whole run"
    return 0
}
