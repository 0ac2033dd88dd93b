#!/usr/bin/env bash
# check_excerpts.sh DOC SOURCE_DIR: every code block of DOC preceded by a line
# `<!-- excerpt of PATH -->` must be a piece of the file PATH (relative to SOURCE_DIR), word for
# word, so that what the docs show is what compiles.
set -euo pipefail
doc="$1"
source_dir="$2"
checked=0
path="" block="" in_block=0
while IFS= read -r line; do
  if [[ $in_block == 1 ]]; then
    if [[ "$line" == '```' ]]; then
      file="$(cat "$source_dir/$path")"
      if [[ "$file" != *"$block"* ]]; then
        echo "FAILED: the excerpt of $path in $doc is not the file's text:"
        echo "$block"
        exit 1
      fi
      checked=$((checked + 1))
      in_block=0 path=""
    else
      block+="${block:+$'\n'}$line"
    fi
  elif [[ "$line" =~ ^\<!--\ excerpt\ of\ ([^ ]+)\ --\>$ ]]; then
    path="${BASH_REMATCH[1]}"
  elif [[ -n "$path" && "$line" == '```'* ]]; then
    in_block=1 block=""
  fi
done <"$doc"
if [[ $checked == 0 ]]; then
  echo "FAILED: no excerpt found in $doc"
  exit 1
fi
echo "$checked excerpt(s) of $doc match their files"
