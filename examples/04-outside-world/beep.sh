#!/bin/sh
# beep.sh WORD: a `kind: command` program (docs/controller-protocol.md, "Commands").
# The params come as one JSON object on stdin; the controller messages go to stdout, one JSON
# object a line (without "run"). Exit 0: succeeded; `beep.sh fail` jams and exits 3, so the
# behavior fails with the last lines of stderr ("beeper jammed") as its reason.
word=${1:-beep}
params=$(cat)   # read all of stdin (the runtime writes it, then closes it)

if [ "$word" = fail ]; then
    echo "beeper jammed" >&2
    exit 3
fi
printf 'beep.sh: params %s\n' "$params" >&2

# WORD as a JSON string: escape backslashes and double quotes.
json_word=$(printf '%s' "$word" | sed 's/\\/\\\\/g; s/"/\\"/g')
printf '{"type":"progress","fraction":0.5,"note":"beeping %s"}\n' "$json_word"
printf '{"type":"value","name":"last_beep","value":"%s"}\n' "$json_word"
sleep 0.2 2>/dev/null || sleep 1   # a fraction of a second where sleep takes one
exit 0
