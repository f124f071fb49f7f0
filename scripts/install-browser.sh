#!/usr/bin/env bash
# Installs Debian's Chromium and xmllint for the headless-browser check of the HTML report
# (tests/browser/check_report.sh). Separate from install-deps.sh because only that check needs
# them. Idempotent.
set -euo pipefail
packages=(chromium libxml2-utils)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-browser: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-browser: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-browser: must run as root to install packages" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
