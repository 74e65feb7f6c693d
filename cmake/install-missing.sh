# Sourced by cmake/setup.sh and cmake/cross-build.sh: install_missing LIST_FILE [SUFFIX]
# installs the Debian packages of LIST_FILE that are not installed yet. A line is a package and,
# optionally, a command: the package is then only installed when that command is absent. SUFFIX
# (e.g. ":arm64") is appended to every package name that does not already end in one.
install_missing() {
  local list=$1 suffix=${2:-} missing=() pkg command
  while read -r pkg command; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    [[ -n "$suffix" && "$pkg" != *:* ]] && pkg+=$suffix
    if [[ -n "$command" ]]; then
      command -v "$command" >/dev/null 2>&1 || missing+=("$pkg")
    else
      dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
    fi
  done < "$list"
  if ((${#missing[@]})); then
    echo "setup: installing missing Debian packages: ${missing[*]}"
    as_root apt-get update -qq
    DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: all required Debian packages are installed"
  fi
}

as_root() {
  if [[ $(id -u) -eq 0 ]]; then "$@"; else sudo "$@"; fi
}
