#!/usr/bin/env bash
# Render the README's picture of the bid sheet with the same command a user runs.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
photocost bid -o "$tmp/bid-sheet.pdf"
pdftoppm -png -r 80 -singlefile "$tmp/bid-sheet.pdf" docs/bid-sheet
echo "wrote docs/bid-sheet.png"
