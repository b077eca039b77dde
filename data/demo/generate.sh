#!/bin/sh
# Regenerates every demo dataset of data/demo/ from its hidden truth, with fixed seeds:
#
#   data/demo/generate.sh [BUILD_DIR]        (default BUILD_DIR: build)
#
# Run from anywhere; it works in the repository root, with the relative paths the shipped
# manifests (generated.yaml) record. Needs armfit_synth built in BUILD_DIR. The ctest
# "synth: regenerating a demo dataset gives the shipped files" reads the seeds from the
# `gen` lines below.
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build}
case "$build" in /*) ;; *) build="$PWD/$build" ;; esac
synth="$build/apps/armfit_synth"
[ -x "$synth" ] || { echo "generate.sh: $synth not found (build first, or give the build folder)" >&2; exit 1; }

gen() {
  rm -rf "data/demo/$1"
  "$synth" --subject "data/demo/$1.yaml" --truth "data/demo/truth/$1.truth.yaml" --seed "$2" \
    --format angle --out "data/demo/$1" --quiet
}

gen none_P1 101
gen none_P2 102
gen none_P3 103
gen none_P4 104
gen joint_limit_stiffening 105
gen stretch_reflex 106
gen joint_coulomb_friction 107
gen inertia_error 110
gen thixotropy 115
gen muscle_passive_nonlinear 108
gen gravity_moment_error 111
gen quadratic_damping 113
gen residual_muscle_tone 109
gen orientation_offset 112
gen angle_offset 114
gen fading_muscle_tone 116
gen orientation_per_experiment 117
gen joint_centre_error 118
