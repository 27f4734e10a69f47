#!/usr/bin/env bash
# The README's first command: install dependencies, build, generate a branching example cloud
# and extract its skeleton.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh
mkdir -p out
build/examples/make_example_cloud out/example_tree.xyz
build/geoskel extract out/example_tree.xyz -o out/example_tree.swc --labels out/example_tree_labels.ply
echo "skeleton written to $(pwd)/out/example_tree.swc (labels: out/example_tree_labels.ply)"
# See it: the viewer page (open it in a browser, from disk) and a picture of three views.
build/geoskel view out/example_tree_labels.ply out/example_tree.swc -o out/example_view.html
build/geoskel render out/example_tree.xyz out/example_tree.swc -o out/example.svg
echo "viewer page: $(pwd)/out/example_view.html, picture: out/example.svg"
