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
