#!/usr/bin/env bash
# bash examples/fig12-rheology/run.sh [quick|full] [nprocs]
exec bash "$(dirname "${BASH_SOURCE[0]}")/../../scripts/run-example.sh" "$(dirname "${BASH_SOURCE[0]}")" "$@"
