#!/usr/bin/env bash
# The design card's one-way dependencies, checked on the #include lines themselves:
#   estimator/  Eigen and the standard library only: no I/O, no OS, no other project folder
#   hal/        no project folder but itself
#   drivers/    hal only
#   sim_hal/    hal only: it never sees firmware, drivers or estimator code, and they never see it
#   firmware/   never a header that lives under tools/; the simulation only in firmware/sim_board/
#               (the one simulated-board builder), firmware/app/ (the program that uses it) and
#               the Cortex-M4F's simulated-unit image (firmware/mcu/sim_image_main.cpp)
#   firmware/mavlink/  the wire protocol is heap-free and does no I/O (its build-time generator aside)
#   tools/      the simulation only in tools/bench/, which scores against the truth
set -u
root=${1:?usage: check_boundaries.sh SOURCE_DIR}
cd "$root" || exit 2
status=0

sources() {  # sources FOLDER...: the C++ files below the folders
  find "$@" -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.h' \) 2>/dev/null | sort
}

report() {  # report WHY HITS
  if [[ -n "$2" ]]; then
    echo "boundary violated: $1"
    echo "$2"
    status=1
  fi
}

# forbid FOLDER PATTERN WHY [EXEMPT]: no include line of FOLDER matches PATTERN (files matching
# the EXEMPT path pattern aside).
forbid() {
  local hits
  hits=$(sources "$1" | { if [[ -n "${4:-}" ]]; then grep -vE "$4"; else cat; fi; } | xargs -r grep -nHE "$2" || true)
  report "$3" "$hits"
}

# only FOLDER ALLOWED WHY: every project include (driftless/...) of FOLDER is one of ALLOWED.
only() {
  local hits
  hits=$(sources "$1" | xargs -r grep -nHE "${inc}driftless/" | grep -vE "[<\"]driftless/($2)/" || true)
  report "$3" "$hits"
}

inc='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]'
for folder in estimator hal drivers sim_hal firmware tools; do
  [[ -d $folder ]] || { echo "check_boundaries.sh: no folder $folder in $root"; exit 2; }
done

only estimator 'estimator' "estimator/ depends on Eigen only"
forbid estimator "${inc}(iostream|fstream|cstdio|stdio\.h|thread|mutex|chrono|unistd\.h|fcntl\.h|sys/)" "estimator/ does no I/O and uses no OS"
only hal 'hal' "hal/ is the bottom layer"
only drivers 'drivers|hal' "drivers/ are written only against hal/"
only sim_hal 'sim_hal|hal' "sim_hal/ never includes firmware, drivers or estimator code"
forbid firmware "${inc}driftless/sim_hal/" "the firmware loop never sees the simulation" '^firmware/((app|sim_board)/|mcu/sim_image_main\.cpp$)'
forbid tools "${inc}driftless/sim_hal/" "laptop tools never see the simulation" '^tools/bench/'
forbid firmware/mavlink "${inc}(string|vector|map|deque|list|memory|functional|iostream|fstream|sstream|cstdio|fmt/)[>.\"/]" \
  "the MAVLink library is heap-free and does no I/O" '^firmware/mavlink/generator/'

# Nothing under firmware/ includes a header that lives under tools/: an include whose path names
# a file under tools/ and no file elsewhere in the project.
tool_headers=$(find tools -type f \( -name '*.hpp' -o -name '*.h' \) | sort)
elsewhere_headers=$(find estimator hal drivers sim_hal firmware -type f \( -name '*.hpp' -o -name '*.h' \) | sort)
hits=""
while IFS=: read -r file line text; do
  included=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^>"]+)[>"].*/\1/' <<<"$text")
  if grep -qE "(^|/)${included//./\\.}\$" <<<"$tool_headers" && ! grep -qE "(^|/)${included//./\\.}\$" <<<"$elsewhere_headers"; then
    hits+="$file:$line:$text"$'\n'
  fi
done < <(sources firmware | xargs -r grep -nHE "${inc}" || true)
report "firmware/ never includes a header that lives under tools/" "${hits%$'\n'}"

[[ $status -eq 0 ]] && echo "include boundaries hold"
exit $status
