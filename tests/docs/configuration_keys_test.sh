#!/usr/bin/env bash
# docs/use/configuration-keys.md is what `ancat config --reference` prints (generated from the
# parameter tables). Regenerate with: ancat config --reference > docs/use/configuration-keys.md
set -euo pipefail
source_dir=${1:?usage: configuration_keys_test.sh SOURCE_DIR}
if ! diff <("$ANCAT" config --reference) "$source_dir/docs/use/configuration-keys.md" >/dev/null; then
  echo "FAIL docs/use/configuration-keys.md is out of date: ancat config --reference > docs/use/configuration-keys.md"
  exit 1
fi
echo "docs/use/configuration-keys.md matches ancat config --reference"
