# bash completion for mdesc.
# Generated from the CLI definition (src/cli) by `mdesc __complete bash`; do not edit.
# Refresh it with: MDESC_UPDATE_GOLDEN=1 build/bin/mdesc_tests --gtest_filter='Docs*'

# Directories, and files ending in one of the given extensions ("*": any file).
_mdesc_files() {
  local ext
  compopt -o filenames 2>/dev/null
  COMPREPLY=($(compgen -d -- "$cur"))
  for ext in "$@"; do
    if [[ $ext == '*' ]]; then
      COMPREPLY+=($(compgen -f -- "$cur"))
    else
      COMPREPLY+=($(compgen -f -X "!*.$ext" -- "$cur"))
    fi
  done
}

_mdesc() {
  local cur="${COMP_WORDS[COMP_CWORD]}" prev="${COMP_WORDS[COMP_CWORD-1]}"
  local cmd="" start=1 i n skip
  for ((i = 1; i < COMP_CWORD; i++)); do
    case "${COMP_WORDS[i]}" in
      lint|fmt|init|ground|score|explain|eval|fit|simulate|live|lsp|schema|help) cmd="${COMP_WORDS[i]}"; start=$((i + 1)); break ;;
    esac
  done
  case "$cmd" in
    "")
      COMPREPLY=($(compgen -W 'lint fmt init ground score explain eval fit simulate live lsp schema help -h --help --version' -- "$cur"))
      ;;
    lint)
      case "$prev" in
        --world) _mdesc_files json pddl; return ;;
        --format) COMPREPLY=($(compgen -W 'text json sarif' -- "$cur")); return ;;
        -W) :; return ;;
        --error-limit) :; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
        -o|--output) _mdesc_files *; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --world --format --fix --werror -W --error-limit --color -o --output' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --world|--format|-W|--error-limit|--color|-o|--output) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        *) _mdesc_files pddl json ndjson csv ;;
      esac
      ;;
    fmt)
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help -i --in-place --check' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        *) _mdesc_files pddl ;;
      esac
      ;;
    init)
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) : ;;
      esac
      ;;
    ground)
      case "$prev" in
        --geometry) _mdesc_files json; return ;;
        --schema) :; return ;;
        --max-actions) :; return ;;
        --format) COMPREPLY=($(compgen -W 'text json ndjson csv' -- "$cur")); return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
        -o|--output) _mdesc_files *; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --geometry --reachable --schema --count --max-actions --format --color -o --output' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --geometry|--schema|--max-actions|--format|--color|-o|--output) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ;;
      esac
      ;;
    score)
      case "$prev" in
        --recognizer) COMPREPLY=($(compgen -W 'fused bayes argmax maxent' -- "$cur")); return ;;
        --beta) :; return ;;
        --tau) :; return ;;
        --maxent-beta) :; return ;;
        --maxent-tau) :; return ;;
        --horizon) :; return ;;
        --fused-beta) :; return ;;
        --fused-beta-g) :; return ;;
        --fused-horizon) :; return ;;
        --switch-time) :; return ;;
        --fused-floor) :; return ;;
        --fused-lambda) :; return ;;
        --threshold) :; return ;;
        --lambda) :; return ;;
        --d0) :; return ;;
        --eps-v) :; return ;;
        --eps-w) :; return ;;
        --eps-d) :; return ;;
        --max-gap) :; return ;;
        --params) :; return ;;
        --top) :; return ;;
        --format) COMPREPLY=($(compgen -W 'text ndjson csv' -- "$cur")); return ;;
        --plot) _mdesc_files svg; return ;;
        -j|--jobs) :; return ;;
        --geometry) _mdesc_files json; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
        -o|--output) _mdesc_files *; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --recognizer --beta --tau --maxent-beta --maxent-tau --horizon --fused-beta --fused-beta-g --fused-horizon --switch-time --fused-floor --fused-lambda --threshold --lambda --d0 --eps-v --eps-w --eps-d --max-gap --params --top --format --summary --plot -j --jobs --geometry --color -o --output' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --recognizer|--beta|--tau|--maxent-beta|--maxent-tau|--horizon|--fused-beta|--fused-beta-g|--fused-horizon|--switch-time|--fused-floor|--fused-lambda|--threshold|--lambda|--d0|--eps-v|--eps-w|--eps-d|--max-gap|--params|--top|--format|--plot|-j|--jobs|--geometry|--color|-o|--output) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ndjson csv ;;
        *) _mdesc_files ndjson csv ;;
      esac
      ;;
    explain)
      case "$prev" in
        --linear) :; return ;;
        --angular) :; return ;;
        --position) :; return ;;
        --trace) _mdesc_files ndjson csv; return ;;
        --at) :; return ;;
        --recognizer) COMPREPLY=($(compgen -W 'fused bayes argmax maxent' -- "$cur")); return ;;
        --beta) :; return ;;
        --tau) :; return ;;
        --maxent-beta) :; return ;;
        --maxent-tau) :; return ;;
        --horizon) :; return ;;
        --fused-beta) :; return ;;
        --fused-beta-g) :; return ;;
        --fused-horizon) :; return ;;
        --switch-time) :; return ;;
        --fused-floor) :; return ;;
        --fused-lambda) :; return ;;
        --threshold) :; return ;;
        --lambda) :; return ;;
        --d0) :; return ;;
        --eps-v) :; return ;;
        --eps-w) :; return ;;
        --eps-d) :; return ;;
        --max-gap) :; return ;;
        --params) :; return ;;
        --format) COMPREPLY=($(compgen -W 'text json' -- "$cur")); return ;;
        --geometry) _mdesc_files json; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
        -o|--output) _mdesc_files *; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --linear --angular --position --trace --at --recognizer --beta --tau --maxent-beta --maxent-tau --horizon --fused-beta --fused-beta-g --fused-horizon --switch-time --fused-floor --fused-lambda --threshold --lambda --d0 --eps-v --eps-w --eps-d --max-gap --params --format --geometry --color -o --output' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --linear|--angular|--position|--trace|--at|--recognizer|--beta|--tau|--maxent-beta|--maxent-tau|--horizon|--fused-beta|--fused-beta-g|--fused-horizon|--switch-time|--fused-floor|--fused-lambda|--threshold|--lambda|--d0|--eps-v|--eps-w|--eps-d|--max-gap|--params|--format|--geometry|--color|-o|--output) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ;;
        2) : ;;
      esac
      ;;
    eval)
      case "$prev" in
        --recognizer) COMPREPLY=($(compgen -W 'fused bayes argmax maxent all' -- "$cur")); return ;;
        --beta) :; return ;;
        --tau) :; return ;;
        --maxent-beta) :; return ;;
        --maxent-tau) :; return ;;
        --horizon) :; return ;;
        --fused-beta) :; return ;;
        --fused-beta-g) :; return ;;
        --fused-horizon) :; return ;;
        --switch-time) :; return ;;
        --fused-floor) :; return ;;
        --fused-lambda) :; return ;;
        --threshold) :; return ;;
        --lambda) :; return ;;
        --d0) :; return ;;
        --eps-v) :; return ;;
        --eps-w) :; return ;;
        --eps-d) :; return ;;
        --max-gap) :; return ;;
        --params) :; return ;;
        --param) :; return ;;
        --min-accuracy) :; return ;;
        --format) COMPREPLY=($(compgen -W 'text json csv' -- "$cur")); return ;;
        --plot) _mdesc_files svg; return ;;
        --merge) _mdesc_files json; return ;;
        -j|--jobs) :; return ;;
        --geometry) _mdesc_files json; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
        -o|--output) _mdesc_files *; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --recognizer --beta --tau --maxent-beta --maxent-tau --horizon --fused-beta --fused-beta-g --fused-horizon --switch-time --fused-floor --fused-lambda --threshold --lambda --d0 --eps-v --eps-w --eps-d --max-gap --params --param --min-accuracy --format --plot --merge -j --jobs --geometry --color -o --output' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --recognizer|--beta|--tau|--maxent-beta|--maxent-tau|--horizon|--fused-beta|--fused-beta-g|--fused-horizon|--switch-time|--fused-floor|--fused-lambda|--threshold|--lambda|--d0|--eps-v|--eps-w|--eps-d|--max-gap|--params|--param|--min-accuracy|--format|--plot|--merge|-j|--jobs|--geometry|--color|-o|--output) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ndjson csv ;;
        *) _mdesc_files ndjson csv ;;
      esac
      ;;
    fit)
      case "$prev" in
        --recognizer) COMPREPLY=($(compgen -W 'fused bayes argmax maxent all' -- "$cur")); return ;;
        --beta) :; return ;;
        --tau) :; return ;;
        --maxent-beta) :; return ;;
        --maxent-tau) :; return ;;
        --horizon) :; return ;;
        --fused-beta) :; return ;;
        --fused-beta-g) :; return ;;
        --fused-horizon) :; return ;;
        --switch-time) :; return ;;
        --fused-floor) :; return ;;
        --fused-lambda) :; return ;;
        --threshold) :; return ;;
        --lambda) :; return ;;
        --d0) :; return ;;
        --eps-v) :; return ;;
        --eps-w) :; return ;;
        --eps-d) :; return ;;
        --max-gap) :; return ;;
        --params) :; return ;;
        --objective) COMPREPLY=($(compgen -W 'log-loss top1' -- "$cur")); return ;;
        --folds) :; return ;;
        -j|--jobs) :; return ;;
        -o|--output) :; return ;;
        --geometry) _mdesc_files json; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --recognizer --beta --tau --maxent-beta --maxent-tau --horizon --fused-beta --fused-beta-g --fused-horizon --switch-time --fused-floor --fused-lambda --threshold --lambda --d0 --eps-v --eps-w --eps-d --max-gap --params --objective --folds -j --jobs -o --output --geometry --color' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --recognizer|--beta|--tau|--maxent-beta|--maxent-tau|--horizon|--fused-beta|--fused-beta-g|--fused-horizon|--switch-time|--fused-floor|--fused-lambda|--threshold|--lambda|--d0|--eps-v|--eps-w|--eps-d|--max-gap|--params|--objective|--folds|-j|--jobs|-o|--output|--geometry|--color) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ndjson csv ;;
        *) _mdesc_files ndjson csv ;;
      esac
      ;;
    simulate)
      case "$prev" in
        --action) :; return ;;
        --style) COMPREPLY=($(compgen -W 'auto above side' -- "$cur")); return ;;
        --seed) :; return ;;
        -o|--output) _mdesc_files ndjson; return ;;
        --max-samples) :; return ;;
        --rate) :; return ;;
        --max-speed) :; return ;;
        --noise) :; return ;;
        --heading-noise) :; return ;;
        --reaim-min) :; return ;;
        --reaim-max) :; return ;;
        --pause-rate) :; return ;;
        --pause-max) :; return ;;
        --hesitation) :; return ;;
        --dead-zone) :; return ;;
        --levels) :; return ;;
        --crosstalk) :; return ;;
        --linear-scale) :; return ;;
        --angular-scale) :; return ;;
        --rest-fraction) :; return ;;
        --burst) :; return ;;
        --hesitate-switches) :; return ;;
        --autonomy) :; return ;;
        --assist-error) :; return ;;
        --correction-rate) :; return ;;
        --geometry) _mdesc_files json; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --action --style --seed -o --output --max-samples --rate --max-speed --noise --heading-noise --reaim-min --reaim-max --pause-rate --pause-max --hesitation --dead-zone --levels --crosstalk --linear-scale --angular-scale --rest-fraction --burst --saturate --hesitate-switches --autonomy --assist-error --correction-rate --events --geometry --color' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --action|--style|--seed|-o|--output|--max-samples|--rate|--max-speed|--noise|--heading-noise|--reaim-min|--reaim-max|--pause-rate|--pause-max|--hesitation|--dead-zone|--levels|--crosstalk|--linear-scale|--angular-scale|--rest-fraction|--burst|--hesitate-switches|--autonomy|--assist-error|--correction-rate|--geometry|--color) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ;;
      esac
      ;;
    live)
      case "$prev" in
        --input) :; return ;;
        --arm) :; return ;;
        --rate) :; return ;;
        --duration) :; return ;;
        --record) _mdesc_files ndjson; return ;;
        --record-bag) _mdesc_files bag; return ;;
        --format) COMPREPLY=($(compgen -W 'text ndjson' -- "$cur")); return ;;
        --recognizer) COMPREPLY=($(compgen -W 'fused bayes argmax maxent' -- "$cur")); return ;;
        --beta) :; return ;;
        --tau) :; return ;;
        --maxent-beta) :; return ;;
        --maxent-tau) :; return ;;
        --horizon) :; return ;;
        --fused-beta) :; return ;;
        --fused-beta-g) :; return ;;
        --fused-horizon) :; return ;;
        --switch-time) :; return ;;
        --fused-floor) :; return ;;
        --fused-lambda) :; return ;;
        --threshold) :; return ;;
        --lambda) :; return ;;
        --d0) :; return ;;
        --eps-v) :; return ;;
        --eps-w) :; return ;;
        --eps-d) :; return ;;
        --max-gap) :; return ;;
        --params) :; return ;;
        --max-linear) :; return ;;
        --max-angular) :; return ;;
        --input-timeout) :; return ;;
        --arm-timeout) :; return ;;
        --max-lateness) :; return ;;
        --connect-timeout) :; return ;;
        --dead-zone) :; return ;;
        --linear-scale) :; return ;;
        --angular-scale) :; return ;;
        --axis-map) :; return ;;
        --device-full-scale) :; return ;;
        --twist-topic) :; return ;;
        --geometry) _mdesc_files json; return ;;
        --color) COMPREPLY=($(compgen -W 'auto always never' -- "$cur")); return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --input --arm --rate --duration --record --record-bag --format --realtime --recognizer --beta --tau --maxent-beta --maxent-tau --horizon --fused-beta --fused-beta-g --fused-horizon --switch-time --fused-floor --fused-lambda --threshold --lambda --d0 --eps-v --eps-w --eps-d --max-gap --params --max-linear --max-angular --input-timeout --arm-timeout --max-lateness --connect-timeout --dead-zone --linear-scale --angular-scale --axis-map --device-full-scale --twist-topic --geometry --color' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          --input|--arm|--rate|--duration|--record|--record-bag|--format|--recognizer|--beta|--tau|--maxent-beta|--maxent-tau|--horizon|--fused-beta|--fused-beta-g|--fused-horizon|--switch-time|--fused-floor|--fused-lambda|--threshold|--lambda|--d0|--eps-v|--eps-w|--eps-d|--max-gap|--params|--max-linear|--max-angular|--input-timeout|--arm-timeout|--max-lateness|--connect-timeout|--dead-zone|--linear-scale|--angular-scale|--axis-map|--device-full-scale|--twist-topic|--geometry|--color) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) _mdesc_files pddl ;;
        1) _mdesc_files json pddl ;;
      esac
      ;;
    lsp)
      case "$prev" in
        --debounce-ms) :; return ;;
        --max-message-mib) :; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help --stdio --debounce-ms --max-message-mib' -- "$cur"))
        return
      fi
      ;;
    schema)
      case "$prev" in
        -o|--output) _mdesc_files *; return ;;
      esac
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help -o --output' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          -o|--output) skip=1 ;;
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) COMPREPLY=($(compgen -W 'world trace params' -- "$cur")) ;;
      esac
      ;;
    help)
      if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '-h --help' -- "$cur"))
        return
      fi
      n=0 skip=0
      for ((i = start; i < COMP_CWORD; i++)); do
        if ((skip)); then skip=0; continue; fi
        case "${COMP_WORDS[i]}" in
          -*) ;;
          *) ((n++)) ;;
        esac
      done
      case $n in
        0) COMPREPLY=($(compgen -W 'lint fmt init ground score explain eval fit simulate live lsp schema help' -- "$cur")) ;;
      esac
      ;;
  esac
}
complete -F _mdesc mdesc
