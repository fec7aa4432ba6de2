#!/bin/sh
# The folders' #include order: a folder includes headers of its own layer's folders below
# it only (the build cannot stop it: the repository root is every target's include folder).
# Usage: layers.sh SOURCE_DIR. Prints each include that points up or sideways; exit 1 if any.
set -eu
cd "$1"
# Each library folder and the folders it may include, as its CMake target links them.
allowed() {
  case "$1" in
    sim) echo "" ;;
    controllers) echo "sim" ;;
    agents) echo "sim controllers" ;;
    scenarios) echo "sim controllers agents" ;;
    analysis) echo "sim controllers agents scenarios" ;;
    render) echo "sim controllers agents scenarios" ;;
    experiment) echo "sim controllers agents scenarios analysis" ;;
  esac
}
bad=0
for folder in sim controllers agents scenarios analysis render experiment; do
  ok=" $folder $(allowed $folder) "
  for inc in $(grep -rhoE '^#include "[a-z_]+/' "$folder" --include='*.cpp' --include='*.h' | sed -E 's/^#include "//; s/\/$//' | sort -u); do
    case "$ok" in
      *" $inc "*) ;;
      *) echo "$folder/ includes $inc/: $(grep -rlE "^#include \"$inc/" "$folder" | tr '\n' ' ')"; bad=1 ;;
    esac
  done
done
[ "$bad" = 0 ] && echo "layers: every library folder includes only the folders below it"
exit "$bad"
