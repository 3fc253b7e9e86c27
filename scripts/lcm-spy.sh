#!/usr/bin/env bash
# lcm-spy with the tactus types, so that every channel is decoded. Debian 12's own launcher
# (/usr/bin/lcm-spy) passes -Xincgc, which Java 9 and later refuse ("Unrecognized VM option"),
# and knows no project types; this starts the same program without it, with
# build/generated/java/tactus_lcm.jar on the class path (built when a JDK and liblcm-java
# are installed: scripts/bootstrap.sh --java). Needs a display.
#
#   scripts/lcm-spy.sh [--build build] [--lcm-url URL]     (default: tactus's URL, ttl=0)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
URL='udpm://239.255.76.67:7667?ttl=0'
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift 2 ;;
    --lcm-url) URL=$2; shift 2 ;;
    --lcm-url=*) URL=${1#--lcm-url=}; shift ;;
    -h|--help) sed -n 2,9p "$0"; exit 0 ;;
    *) echo "lcm-spy.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
JAR=$BUILD/generated/java/tactus_lcm.jar
for f in /usr/share/java/lcm.jar /usr/share/java/jchart2d.jar "$JAR"; do
  [ -f "$f" ] || { echo "lcm-spy.sh: $f missing (scripts/bootstrap.sh --java, then cmake --build $BUILD)" >&2; exit 1; }
done
exec java -Djava.net.preferIPv4Stack=true -Xmx256m -ea \
  -cp "/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar:$JAR" lcm.spy.Spy --lcm-url="$URL"
