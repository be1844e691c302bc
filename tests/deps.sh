#!/bin/sh
# deps.sh — install the Debian packages pendular needs, when run as root and
# something is missing.  As a normal user it only reports what is missing.
# Then the node tools of the tests (tests/node: playwright-core, which drives
# Debian's chromium, and @redocly/cli), from the npm registry, as pinned in
# tests/node/package-lock.json.
PKGS="zlib1g-dev libmicrohttpd-dev libjansson-dev libsqlite3-dev libcmocka-dev libcurl4-openssl-dev curl clang libclang-rt-14-dev valgrind wrk
      pkg-config help2man nginx chromium nodejs python3 cppcheck"
node_tools() {
    [ -d "$(dirname "$0")/node/node_modules/playwright-core" ] &&
        [ -d "$(dirname "$0")/node/node_modules/@redocly/cli" ] && return 0
    command -v npm >/dev/null || return 0
    echo "deps: npm ci in tests/node"
    (cd "$(dirname "$0")/node" && npm ci --no-audit --no-fund --loglevel=error) ||
        { echo "deps: npm ci failed" >&2; [ "${CI:-}" != true ]; }
}
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && { node_tools; exit; }
if [ "$(id -u)" = 0 ]; then
    echo "deps: installing$missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -qq $missing >/dev/null 2>&1 ||
        { apt-get update -qq && apt-get install -y -qq $missing; } || exit 1
    node_tools
else
    echo "deps: missing$missing (run 'make test' as root to install them, or apt-get install them)" >&2
    exit 1
fi
