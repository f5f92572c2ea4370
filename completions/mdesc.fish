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
complete -c mdesc -n '__fish_seen_subcommand_from schema' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from schema' -x -a 'world trace'
complete -c mdesc -n '__fish_seen_subcommand_from help' -s h -l help -d 'Print this help message and exit'
complete -c mdesc -n '__fish_seen_subcommand_from help' -x -a 'lint ground schema help'
