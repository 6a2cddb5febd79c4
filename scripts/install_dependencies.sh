#!/usr/bin/env bash
# The Debian 12 packages the project needs (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq build-essential cmake python3 \
  libcgal-dev libcgal-demo libeigen3-dev libboost-dev libspectra-dev libsuitesparse-dev libceres-dev \
  libgmp-dev libmpfr-dev libpng-dev doxygen \
  libcgal-qt5-dev qtbase5-dev libqt5opengl5-dev libqt5svg5-dev qtscript5-dev xvfb xauth libgl1-mesa-dri > /dev/null
