# SPDX-License-Identifier: GPL-3.0-or-later
# bash completion for oceanrl: the commands, each command's options, the values of options
# with a fixed set of values, and files by kind (.nc data and policies, .json configs).
# Installed as share/bash-completion/completions/oceanrl; tests/packaging/check.sh keeps the
# option lists equal to what the program accepts and documents.

_oceanrl_run_values='--data --grid --time-range --depth --time-index --past-last-time --start --goal --goal-radius
  --goal-radius-fraction --vmax --dt --turn --substeps --heading-mode --max-steps --obstacle
  --coast --no-go --bathymetry --bottom-clearance --clearance
  --episodes --epsilon --alpha --lambda --gamma --seed --initial-value --epsilon-final
  --alpha-final --preset --tilings --tiles --time-tiles --config --tile-region --tile-margin'
_oceanrl_run_switches='--surface --time-varying --tile-heading --tile-time --random-start-hour'

_oceanrl_options() {
  case $1 in
    info) echo --at --depth --time-index --surface --json --help ;;
    train) echo "$_oceanrl_run_values $_oceanrl_run_switches" --out --init-policy \
      --waypoint-spacing --seeds --overwrite --quiet --plots --json --timings \
      --allow-changed-data --help ;;
    bench) echo "$_oceanrl_run_values $_oceanrl_run_switches" --repeat --help ;;
    render) echo --data --out --run --depth --time-index --width --height --surface \
      --overwrite --help ;;
    optimal) echo --data --depth --time-index --past-last-time --start --goal --goal-radius \
      --goal-radius-fraction --vmax --dt --coast --no-go --bathymetry --bottom-clearance --clearance --resolution --out --surface --time-varying \
      --overwrite --quiet --json --help ;;
    check) echo --data --depth --time-index --past-last-time --vmax --coast --no-go --bathymetry \
      --bottom-clearance --clearance \
      --surface --time-varying --json --help ;;
    evaluate) echo --policy --out --data --time-index --depth --past-last-time --max-steps \
      --waypoint-spacing --time-varying --surface --overwrite --quiet --all-hours --json --help ;;
    sweep) echo --config --preset --out --only --threads --episodes --seeds --list --resume \
      --overwrite --no-plots --quiet --timings --help ;;
    merge) echo --smoothing --partial --no-plots --quiet --help ;;
  esac
}

# Files whose names end in one of the suffixes given, and folders to descend into.
_oceanrl_files() {
  local IFS=$'\n' suffix
  compopt -o filenames 2>/dev/null
  COMPREPLY=($(compgen -d -- "$cur"))
  for suffix in "$@"; do
    COMPREPLY+=($(compgen -f -X "!*.$suffix" -- "$cur"))
  done
}

_oceanrl() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
  local commands='info train bench render optimal check evaluate sweep merge'
  COMPREPLY=()
  if [[ $COMP_CWORD -eq 1 ]]; then
    COMPREPLY=($(compgen -W "$commands --help --version --clean-start --reset" -- "$cur"))
    return
  fi
  local cmd=${COMP_WORDS[1]}
  case $prev in
    --data | --grid | --policy | --init-policy | --bathymetry) _oceanrl_files nc nc4 grd; return ;;
    --config) _oceanrl_files json; return ;;
    --no-go) _oceanrl_files geojson json kml gpkg shp; return ;;
    --run) compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -d -- "$cur")); return ;;
    --out)
      if [[ $cmd == render ]]; then _oceanrl_files png svg pdf; else
        compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -d -- "$cur"))
      fi
      return ;;
    --preset)
      if [[ $cmd == sweep ]]; then COMPREPLY=($(compgen -W 'fig7' -- "$cur"))
      else COMPREPLY=($(compgen -W 'paper best' -- "$cur")); fi
      return ;;
    --past-last-time) COMPREPLY=($(compgen -W 'hold loop' -- "$cur")); return ;;
    --heading-mode) COMPREPLY=($(compgen -W 'goal-relative incremental route-relative' -- "$cur")); return ;;
    --coast) COMPREPLY=($(compgen -W 'gshhg none gshhg:f gshhg:h gshhg:i gshhg:l gshhg:c' -- "$cur")); return ;;
    --obstacle) COMPREPLY=($(compgen -W 'stay end' -- "$cur")); return ;;
    --tile-region) COMPREPLY=($(compgen -W 'field mission' -- "$cur")); return ;;
    --at | --depth | --time-index | --time-range | --start | --goal | --goal-radius | --goal-radius-fraction | \
      --vmax | --dt | --turn | --substeps | --max-steps | --episodes | --epsilon | --alpha | \
      --lambda | --gamma | --seed | --initial-value | --epsilon-final | --alpha-final | \
      --tilings | --tiles | --time-tiles | --tile-margin | --clearance | --bottom-clearance | --waypoint-spacing | --repeat | --width | --height | \
      --resolution | --only | --threads | --seeds | --smoothing)
      return ;;  # a number or a point: nothing to offer
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(_oceanrl_options "$cmd")" -- "$cur"))
  elif [[ $cmd == info ]]; then
    _oceanrl_files nc nc4
  elif [[ $cmd == check ]]; then
    _oceanrl_files gpx geojson json kml csv plan
  elif [[ $cmd == merge ]]; then
    compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -d -- "$cur"))
  fi
}
complete -F _oceanrl oceanrl
