#!/bin/sh
# Stands in for stillpoint-gltf in the cli.gltf_time_limit test: a reader that never ends.
exec sleep 600
