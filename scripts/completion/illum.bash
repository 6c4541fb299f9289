# SPDX-License-Identifier: Apache-2.0
# bash completion for illum (installed as share/bash-completion/completions/illum).
_illum() {
    local cur prev words cword
    if declare -F _init_completion >/dev/null; then
        _init_completion || return
    else
        cur=${COMP_WORDS[COMP_CWORD]}
        prev=${COMP_WORDS[COMP_CWORD - 1]}
        words=("${COMP_WORDS[@]}")
        cword=$COMP_CWORD
    fi
    local command=""
    local i
    for ((i = 1; i < cword; ++i)); do
        case ${words[i]} in
            render | explain | eval | serve | grid) command=${words[i]}; break ;;
        esac
    done
    if [ -z "$command" ]; then
        mapfile -t COMPREPLY < <(compgen -W "render grid explain eval serve --help --version" -- "$cur")
        return
    fi
    case $prev in
        -o | --output | --plot | --figure | --attenuation-plot)
            mapfile -t COMPREPLY < <(compgen -f -- "$cur")
            return
            ;;
        --scene)
            mapfile -t COMPREPLY < <(compgen -f -X '!*.@(yaml|yml)' -- "$cur")
            return
            ;;
        --aov-format) mapfile -t COMPREPLY < <(compgen -W "exr png pfm" -- "$cur"); return ;;
        --only) mapfile -t COMPREPLY < <(compgen -W "ambient diffuse specular" -- "$cur"); return ;;
        --specular) mapfile -t COMPREPLY < <(compgen -W "phong blinn" -- "$cur"); return ;;
        --lang) mapfile -t COMPREPLY < <(compgen -W "en pt" -- "$cur"); return ;;
        --attenuation)
            mapfile -t COMPREPLY < <(compgen -W "none linear quadratic polynomial" -- "$cur")
            return
            ;;
        --aov)
            mapfile -t COMPREPLY < <(compgen -W "ambient diffuse specular reflected transmitted normal depth s0 n_dot_l" -- "$cur")
            return
            ;;
        --set | --width | --height | --samples | --threads | --max-size | --max-memory | --pixel | --point | --normal | \
            --viewer | --viewer-direction | --light | --light-direction | --ka | --kd | --ks | \
            --n | --od | --os | --ia | --ip | --kc | --kl | --kq | --sweep-light | --sweep-viewer | --port | --host | \
            --rows | --cols | --title | --caption | --figure-t | --plot-seconds | --time | --distances)
            return
            ;;
    esac
    local flags
    case $command in
        render) flags="-o --output --set --width --height --samples --scene --threads -q --quiet --aov --aov-format --aov-layers --only --max-size --max-memory --allow-long --help" ;;
        grid) flags="--rows --cols -o --output --title --caption --allow-large --set --width --height --samples --scene --time --threads --lang -q --quiet --help" ;;
        explain) flags="--pixel --json --lang --set --width --height --samples --scene --help" ;;
        serve) flags="--port --host --set --max-size --lang --help" ;;
        eval) flags="--point --normal --viewer --viewer-direction --light --light-direction --ka --kd --ks --n --od --os --ia --ip --specular --attenuation --kc --kl --kq --sweep-light --sweep-viewer --samples --plot --plot-seconds --figure --figure-t --attenuation-plot --distances --json --lang --help" ;;
    esac
    if [[ $cur == -* ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$flags" -- "$cur")
    elif [ "$command" = eval ]; then
        mapfile -t COMPREPLY < <(compgen -f -X '!*.@(yaml|yml)' -- "$cur")
    else
        mapfile -t COMPREPLY < <(compgen -f -X '!*.@(yaml|yml|obj|OBJ)' -- "$cur")
    fi
}
complete -o filenames -o plusdirs -F _illum illum
