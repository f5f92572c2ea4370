# fish completion for mdesc.
# Generated from the CLI definition (src/cli) by `mdesc __complete fish`; do not edit.
# Refresh it with: MDESC_UPDATE_GOLDEN=1 build/bin/mdesc_tests --gtest_filter='Docs*'

# Directories, and files ending in one of the given extensions ("*": any file).
function __mdesc_files
    set -l token (commandline -ct)
    for f in $token*
        if test -d $f
            printf '%s/\n' $f
        else if contains -- '*' $argv
            printf '%s\n' $f
        else
            for ext in $argv
                if string match -q -- "*.$ext" $f
                    printf '%s\n' $f
                end
            end
        end
    end
end

complete -c mdesc -f
complete -c mdesc -n '__fish_use_subcommand' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_use_subcommand' -l version -d 'Display program version information and exit'
complete -c mdesc -n '__fish_use_subcommand' -a lint -d 'Check a domain, and problems or worlds against it'
complete -c mdesc -n '__fish_use_subcommand' -a ground -d 'List the grounded actions applicable in a world (or ever reachable)'
complete -c mdesc -n '__fish_use_subcommand' -a score -d 'Rank the feasible actions for every sample of recorded traces'
complete -c mdesc -n '__fish_use_subcommand' -a explain -d 'Say in plain words why an action is (not) recognized'
complete -c mdesc -n '__fish_use_subcommand' -a schema -d 'Print the JSON Schema of the world or trace format'
complete -c mdesc -n '__fish_use_subcommand' -a help -d 'Show the help of a subcommand'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -l world -x -a '(__mdesc_files json pddl)' -d 'A world or problem to check against the domain (repeatable)'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -l format -x -a 'text json sarif' -d 'text (on stderr), json or sarif (on stdout)'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -l fix -d 'Apply the fix-its that are certainly right, in place'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -l werror -d 'Treat warnings as errors'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -s W -x -d 'no-X: switch warnings X off; error=X: make them errors (X: group, name or code)'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -l error-limit -x -d 'Stop reporting after N errors (0: no limit)'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -l color -x -a 'auto always never' -d 'Colour the text output: auto (on a terminal), always, never'
complete -c mdesc -n '__fish_seen_subcommand_from lint' -x -a '(__mdesc_files pddl json)'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -l geometry -x -a '(__mdesc_files json)' -d 'Geometry JSON (objects[].attributes, manipulator, reachability) for a PDDL problem world'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -l reachable -d 'List the actions that can ever become applicable (relaxed reachability, the set Fast Downward\'s translator instantiates) instead of those applicable now'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -l action -x -d 'Only grounded actions of this action schema'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -l count -d 'Print only the number of grounded actions'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -l format -x -a 'text json ndjson csv' -d 'Output format: text, json, ndjson or csv'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -l color -x -a 'auto always never' -d 'Colour: auto, always or never'
complete -c mdesc -n '__fish_seen_subcommand_from ground' -x -a '(__mdesc_files pddl json)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l recognizer -x -a 'bayes argmax maxent' -d 'Recognizer: bayes (default), argmax (the paper) or maxent'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l beta -x -d 'bayes/argmax: evidence weight per unit cost'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l tau -x -d 'bayes: belief decay time constant (s)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l maxent-beta -x -d 'maxent: rationality per metre of detour (1/m)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l maxent-tau -x -d 'maxent: decay time constant (s), 0 = none'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l threshold -x -d 'Probability an action needs to be the intention (else \'uncertain\')'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l lambda -x -d 'Weight of the proximity term lambda*d/(d+d0)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l d0 -x -d 'Distance scale of the proximity term (m)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l eps-v -x -d 'Linear idle threshold (m/s)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l eps-w -x -d 'Angular idle threshold (rad/s)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l eps-d -x -d '\'Already there\' distance of direction-of (m)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l max-gap -x -d 'A pause longer than this (s) restarts the belief'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l top -x -d 'Ranked actions shown per sample (0 = all feasible)'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l format -x -d 'Output format: text, ndjson or csv'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l summary -d 'Print segments of stable intention (start, end, intention) instead of every sample'
complete -c mdesc -n '__fish_seen_subcommand_from score' -s j -l jobs -x -d 'Score this many traces at once'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l geometry -x -d 'Geometry JSON (objects[].attributes, manipulator, reachability) for a PDDL problem world'
complete -c mdesc -n '__fish_seen_subcommand_from score' -l color -x -d 'Colour: auto, always or never'
complete -c mdesc -n '__fish_seen_subcommand_from score' -x
complete -c mdesc -n '__fish_seen_subcommand_from explain' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l linear -x -d 'Commanded linear velocity VX VY VZ (m/s)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l angular -x -d 'Commanded angular velocity WX WY WZ (rad/s)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l position -x -d 'End-effector position X Y Z (m); default: the world\'s manipulator'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l trace -x -d 'Take the command and the state from this trace ...'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l at -x -d '... at the first sample at or after this time (s)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l recognizer -x -a 'bayes argmax maxent' -d 'Recognizer: bayes (default), argmax (the paper) or maxent'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l beta -x -d 'bayes/argmax: evidence weight per unit cost'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l tau -x -d 'bayes: belief decay time constant (s)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l maxent-beta -x -d 'maxent: rationality per metre of detour (1/m)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l maxent-tau -x -d 'maxent: decay time constant (s), 0 = none'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l threshold -x -d 'Probability an action needs to be the intention (else \'uncertain\')'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l lambda -x -d 'Weight of the proximity term lambda*d/(d+d0)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l d0 -x -d 'Distance scale of the proximity term (m)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l eps-v -x -d 'Linear idle threshold (m/s)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l eps-w -x -d 'Angular idle threshold (rad/s)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l eps-d -x -d '\'Already there\' distance of direction-of (m)'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l max-gap -x -d 'A pause longer than this (s) restarts the belief'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l format -x -d 'Output format: text or json'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l geometry -x -d 'Geometry JSON (objects[].attributes, manipulator, reachability) for a PDDL problem world'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -l color -x -d 'Colour: auto, always or never'
complete -c mdesc -n '__fish_seen_subcommand_from explain' -x
complete -c mdesc -n '__fish_seen_subcommand_from schema' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from schema' -x -a 'world trace'
complete -c mdesc -n '__fish_seen_subcommand_from help' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from help' -x -a 'lint ground score explain schema help'
