#!/usr/bin/env bash
# Installs every build/test dependency of bricklayer from Debian 12 (bookworm) and
# bookworm-backports. Idempotent and quiet when everything is already there.
# bookworm-backports is added only if absent, reusing the URI of the machine's own bookworm
# source (never a hard-coded mirror). No other suite is ever added: a newer
# release's packages would upgrade libc.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev libvulkan-volk-dev glslang-tools spirv-cross spirv-tools vulkan-validationlayers
  directx-headers-dev libglfw3-dev libimgui-dev libglm-dev nlohmann-json3-dev libstb-dev libgtest-dev
  libcli11-dev libtbb-dev
  libopenvdb-dev libopenvdb-tools libboost-iostreams-dev
  xvfb xauth g++-mingw-w64-x86-64
  clang-14 libclang-rt-14-dev  # the fuzz build (ci/build-fuzz.sh): clang's libFuzzer, ASan, UBSan
)
# From bookworm-backports: lavapipe with ray query + AABB acceleration structures.
backports_packages=(mesa-vulkan-drivers)
mesa_min_version=25

need_sudo() { if [ "$(id -u)" -ne 0 ]; then echo sudo; fi; }
SUDO=$(need_sudo)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
mesa_ok=0
if v=$(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null) && [ -n "$v" ]; then
  [ "${v%%.*}" -ge "$mesa_min_version" ] 2>/dev/null && mesa_ok=1
fi
if [ ${#missing[@]} -eq 0 ] && [ $mesa_ok -eq 1 ]; then
  exit 0
fi

# Find the URI of the machine's own bookworm source (deb822 .sources or one-line .list).
find_bookworm_uri() {
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk 'BEGIN{RS=""; IGNORECASE=1}
         /(^|\n)Suites:[^\n]*(^|[ \t])bookworm([ \t]|\n|$)/ && /(^|\n)Types:[^\n]*deb([ \t]|\n|$)/ {
           if (match($0, /(^|\n)URIs:[ \t]*[^ \t\n]+/)) { s=substr($0,RSTART,RLENGTH); sub(/.*URIs:[ \t]*/,"",s); print s; exit }
         }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk '$1=="deb" { i=2; if ($2 ~ /^\[/) { while ($i !~ /\]$/) i++; i++ } if ($(i+1)=="bookworm") { print $i; exit } }' "$f"
  done
}

has_backports() {
  grep -rqsE '(^|[[:space:]])bookworm-backports([[:space:]]|$)' /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null
}

if ! has_backports; then
  uri=$(find_bookworm_uri | head -n 1)
  if [ -z "$uri" ]; then
    echo "install.sh: no bookworm apt source found in /etc/apt/sources.list{,.d}; cannot add bookworm-backports" >&2
    exit 1
  fi
  echo "install.sh: adding bookworm-backports from $uri"
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  {
    echo "Types: deb"
    echo "URIs: $uri"
    echo "Suites: bookworm-backports"
    echo "Components: main"
    [ -f "$keyring" ] && echo "Signed-By: $keyring"
  } | $SUDO tee /etc/apt/sources.list.d/bricklayer-bookworm-backports.sources >/dev/null
fi

echo "install.sh: installing ${missing[*]} ${backports_packages[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
$SUDO apt-get install -y -qq --no-install-recommends -t bookworm-backports "${backports_packages[@]}" >/dev/null
v=$(dpkg-query -W -f='${Version}' mesa-vulkan-drivers)
echo "install.sh: mesa-vulkan-drivers $v"
