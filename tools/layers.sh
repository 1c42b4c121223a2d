#!/bin/sh
# tools/layers.sh — the dependency rule of host/README.md, checked on the
# sources and on the built archives. `make layers` runs it; so does
# tests/sh/layers.sh, which also plants wrong-way dependencies in a copy of
# the tree and checks that this script catches each one.
#
#   sh tools/layers.sh [--root DIR] [--lib DIR] [--no-symbols]
#
# Checks, each printed as "ok ..." or "FAIL ..." with the file or symbol:
#   1. includes: every #include "..." of core/, hal/ and host/ names a file
#      of its own layer or of a layer below it (LAYER_DEPS, closed under
#      "below": host/rig may include core because host/model may);
#   2. symbols: every symbol an archive of build/lib uses from another of
#      our archives is defined in a layer below it; the core uses nothing
#      but libm and the compiler's runtime;
#   3. one definition of each shared helper: the OS clock is read only in
#      hal/clock.c, decimal numbers are read only in host/model/numtext.c,
#      the rig loop options are defaulted only in host/cli/rig_opts.c, a
#      uniform series is interpolated only in host/model/series.c; the
#      muscle solves' safeguarded Newton bracket is written once;
#   4. no reference to notes outside the repository (docs/ holds them).
# Ends with "layers: N passed, N failed"; exits 1 on any failure.
set -u
ROOT=.
LIB=${BUILD:-build}/lib
SYMBOLS=1
while [ $# -gt 0 ]; do
    case "$1" in
    --root) ROOT=$2; shift 2 ;;
    --lib) LIB=$2; shift 2 ;;
    --no-symbols) SYMBOLS=0; shift ;;
    *) echo "usage: $0 [--root DIR] [--lib DIR] [--no-symbols]" >&2; exit 2 ;;
    esac
done
pass=0
fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fail=$((fail + 1)); }

# The layers and the layers each may use directly; what a layer may use is
# this list closed downwards. Bottom first.
LAYER_DEPS='
core:
hal:
host/model: core
host/opt: hal
host/plot:
host/ch3: host/model host/plot hal
host/reproduce: host/model host/opt host/plot
host/diagnose: host/model host/opt host/plot hal
host/rig: host/model hal
host/io: host/model hal
host/cli: host/ch3 host/reproduce host/diagnose host/rig host/io
'
# archive of each layer (build/lib/lib<name>.a)
archive_layer() {
    case "$1" in
    libcore.a) echo core ;; libhal.a) echo hal ;; libmodel.a) echo host/model ;;
    libopt.a) echo host/opt ;; libplot.a) echo host/plot ;; libch3.a) echo host/ch3 ;;
    libreproduce.a) echo host/reproduce ;; libdiagnose.a) echo host/diagnose ;;
    librig.a) echo host/rig ;; libio.a) echo host/io ;; libcli.a) echo host/cli ;; *) echo "" ;;
    esac
}

# allowed LAYER: the layer itself and everything below it, one per line
allowed() {
    echo "$LAYER_DEPS" | awk -v want="$1" '
        NF { name = $1; sub(/:$/, "", name); deps[name] = ""; for (i = 2; i <= NF; i++) deps[name] = deps[name] " " $i }
        END {
            todo[1] = want; n = 1; seen[want] = 1
            for (k = 1; k <= n; k++) {
                m = split(deps[todo[k]], d, " ")
                for (j = 1; j <= m; j++) if (!(d[j] in seen)) { seen[d[j]] = 1; todo[++n] = d[j] }
            }
            for (s in seen) print s
        }'
}

# ---- 1. includes -------------------------------------------------------------
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for l in $(echo "$LAYER_DEPS" | awk 'NF { sub(/:$/, "", $1); print $1 }'); do
    allowed "$l" | sed "s|^|$l |"
done >"$tmp/pairs"
(cd "$ROOT" && find core hal host tests tools -name '*.[ch]' -o -name '*.inc' | sort) >"$tmp/all"
(cd "$ROOT" && find core hal host -name '*.[ch]' | sort) >"$tmp/files"
# file:line:text of every quoted include, resolved as the compiler does
# (the including file's folder first, then -I. = the top of the tree)
(cd "$ROOT" && xargs grep -Hn '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' <"$tmp/files") |
awk -v pairs="$tmp/pairs" -v all="$tmp/all" '
    function layer(p,   a) {
        if (p ~ /^core\//) return "core"
        if (p ~ /^hal\//) return "hal"
        if (p ~ /^host\/[^\/]+\//) { split(p, a, "/"); return a[1] "/" a[2] }
        return ""
    }
    function norm(p,   n, a, out, i, k) {
        n = split(p, a, "/"); k = 0
        for (i = 1; i <= n; i++) {
            if (a[i] == "." || a[i] == "") continue
            if (a[i] == ".." && k > 0) { k--; continue }
            out[++k] = a[i]
        }
        p = ""; for (i = 1; i <= k; i++) p = p (i > 1 ? "/" : "") out[i]
        return p
    }
    BEGIN {
        while ((getline l < pairs) > 0) { split(l, a, " "); ok[a[1] " " a[2]] = 1 }
        while ((getline l < all) > 0) exists[l] = 1
    }
    {
        file = $0; sub(/:.*/, "", file)
        rest = substr($0, length(file) + 2); line = rest; sub(/:.*/, "", line)
        inc = $0; sub(/^[^"]*"/, "", inc); sub(/".*/, "", inc)
        dir = file; sub(/\/[^\/]*$/, "", dir)
        cand = norm(dir "/" inc)
        if (cand in exists) target = cand
        else if (norm(inc) in exists) target = norm(inc)
        else next   # generated (build/gen) or a system header in quotes
        from = layer(file); to = layer(target)
        if (from == "") next
        if (to == "") { print file ":" line ": includes " inc ", which is outside the layers"; next }
        if (!((from " " to) in ok)) print file ":" line ": " from " includes " target " (" to "), a layer it may not use"
    }' >"$tmp/inc_fail"
inc_n=$(wc -l <"$tmp/files")
if [ -s "$tmp/inc_fail" ]; then
    bad "includes: $(wc -l <"$tmp/inc_fail") point the wrong way:"
    sed 's/^/    /' "$tmp/inc_fail"
else
    ok "includes: every include of $inc_n files in core/, hal/, host/ points down or sideways within its layer"
fi

# ---- 2. symbols ----------------------------------------------------------------
if [ "$SYMBOLS" -eq 1 ]; then
    if ! ls "$LIB"/lib*.a >/dev/null 2>&1; then
        bad "symbols: no archives in $LIB (build first: make)"
    else
        : >"$tmp/defs"
        for a in "$LIB"/lib*.a; do
            l=$(archive_layer "$(basename "$a")")
            [ -n "$l" ] || continue
            nm -g --defined-only "$a" 2>/dev/null | awk -v l="$l" 'NF == 3 && $2 ~ /[A-Z]/ { print $3, l }' >>"$tmp/defs"
        done
        sort -u "$tmp/defs" -o "$tmp/defs"
        : >"$tmp/sym_fail"
        for a in "$LIB"/lib*.a; do
            l=$(archive_layer "$(basename "$a")")
            [ -n "$l" ] || continue
            allowed "$l" >"$tmp/allowed"
            nm -u "$a" 2>/dev/null | awk 'NF == 2 && $1 == "U" { print $2 }' | sort -u >"$tmp/undef"
            # symbols defined in one of our archives, with the layer defining them
            awk 'NR == FNR { u[$1] = 1; next } ($1 in u) { print }' "$tmp/undef" "$tmp/defs" |
            while read -r sym def; do
                grep -qx "$def" "$tmp/allowed" ||
                    echo "$(basename "$a") ($l) uses $sym, defined in $def, a layer it may not use"
            done >>"$tmp/sym_fail"
            if [ "$l" = core ]; then
                # the core calls no libc: only libm (double build) and the compiler's runtime
                awk 'NR == FNR { d[$1] = 1; next } !($1 in d) { print }' "$tmp/defs" "$tmp/undef" |
                grep -Ev '^(sin|cos|sincos|tan|atan2|asin|acos|atan|sqrt|fabs|floor|ceil|round|lround|exp|log|pow|fmod|hypot|__[a-z0-9_]+)$' |
                sed 's/^/libcore.a (core) uses /; s/$/, which is neither libm nor the compiler runtime/' >>"$tmp/sym_fail"
            fi
        done
        if [ -s "$tmp/sym_fail" ]; then
            bad "symbols: $(wc -l <"$tmp/sym_fail") point the wrong way:"
            sed 's/^/    /' "$tmp/sym_fail"
        else
            ok "symbols: every symbol taken across the $(ls "$LIB"/lib*.a | wc -l) archives comes from a layer below"
        fi
    fi
fi

# ---- 3. one definition of each shared helper ------------------------------------
# one_place WHAT REGEX ALLOWED_FILE DIRS...: REGEX matches only in ALLOWED_FILE
one_place() {
    what=$1; re=$2; home=$3; shift 3
    hits=$(cd "$ROOT" && grep -rnE "$re" --include='*.c' --include='*.h' --include='*.inc' "$@" 2>/dev/null |
           grep -v "^$home:" | grep -vE '^[^:]+:[0-9]+:[[:space:]]*(/?\*|//)')
    if [ -n "$hits" ]; then
        bad "$what: only in $home, but also in:"
        echo "$hits" | sed 's/^/    /'
    elif ! (cd "$ROOT" && grep -qE "$re" "$home"); then
        bad "$what: $home no longer has it (update tools/layers.sh)"
    else
        ok "$what: one definition ($home)"
    fi
}
one_place "OS clock (clock_gettime, nanosleep)" '\b(clock_gettime|clock_nanosleep|nanosleep)[[:space:]]*\(' \
    hal/clock.c core hal host tests tools
one_place "decimal numbers (strtod)" '\bstrto(d|f|ld)[[:space:]]*\(' host/model/numtext.c host
one_place "whole numbers of options (strtol)" '\bstrto(l|ll|ul|ull|imax|umax)[[:space:]]*\(|\bato(i|l|ll|f)[[:space:]]*\(' \
    host/model/numtext.c host
one_place "rig loop option defaults" 'forecast_mode = -1' host/cli/rig_opts.c host
# one_use WHAT REGEX HOME DIRS...: REGEX matches exactly one line, in HOME
one_use() {
    what=$1; re=$2; home=$3; shift 3
    hits=$(cd "$ROOT" && grep -rnE "$re" --include='*.c' --include='*.h' "$@" 2>/dev/null |
           grep -vE '^[^:]+:[0-9]+:[[:space:]]*(/?\*|//)')
    n=$(printf '%s' "$hits" | grep -c .)
    if [ "$n" -eq 1 ] && echo "$hits" | grep -q "^$home:"; then
        ok "$what: one use ($home)"
    else
        bad "$what: exactly one use in $home expected, found $n:"
        echo "$hits" | sed 's/^/    /'
    fi
}
# the safeguarded Newton step of the muscle solves (bracket, midpoint,
# Newton inside it): core/muscle_cc.h's bracketed_step_k (in core/muscle.c
# until issue 14's fifth pass), used by both solves
one_use "safeguarded Newton bracket" '\? next : mid' core/muscle_cc.h core
one_place "uniform-series interpolation" '\[[a-z]+\] \+ [a-z]+ \* \([a-z]+\[[a-z]+ \+ 1\] - [a-z]+\[[a-z]+\]\)' \
    host/model/series.c host hal

# ---- 4. references outside the repository --------------------------------------
refs=$(cd "$ROOT" && git ls-files 2>/dev/null | grep -v '^tools/layers.sh$' |
       xargs grep -nE 'MODEL-NOTES|shared/notes|(^|[^/])(RIG-BUS|VCAN-VM|CORTEX-M-QEMU)\.md' 2>/dev/null)
if [ -n "$refs" ]; then
    bad "references to notes outside the repository (cite docs/ instead):"
    echo "$refs" | head -n 40 | sed 's/^/    /'
else
    ok "references: nothing cites notes outside the repository"
fi

echo "layers: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
