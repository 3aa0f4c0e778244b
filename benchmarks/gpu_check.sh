#!/usr/bin/env bash
# Issue 12's GPU checks, prepared to run in one call on a lent device machine (its image has a CUDA
# torch, numpy, opencv, click, tqdm, scikit-image and onnxruntime for the CPU; no network, no
# OpenVINO, no imageio-ffmpeg). From this machine, first:
#
#     pip download --no-deps -d .cache/device imageio-ffmpeg==0.6.0   # 29.5 MB (0.8.x: 68 MB, over the carry limit)
#
# then the device tool: run(command="bash benchmarks/gpu_check.sh", carry=[".cache/device"], timeout_s=560).
# What comes back under $OUT: env.txt (GPU, torch, ffmpeg), pytest.txt (the tests marked gpu: the
# detector in torch on CUDA against the CPU, the CUDA provider's test skips without onnxruntime-gpu),
# crowd1080.txt (bench_crowd at 1920x1080 with 8 faces: copy, blur, default, all with --device cuda;
# issue 12's target is default >= 60 fps) and stages1080.txt (bench_pipeline's ms per stage on that
# clip, frame by frame: where the time goes).
set -uo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/gpu_check}
mkdir -p "$OUT"
export PYTHONPATH=$PWD FACEANON_CACHE=/tmp/faceanon-cache PIP_DISABLE_PIP_VERSION_CHECK=1
FRAMES=${FRAMES:-300}
DEVICE=${DEVICE:-cuda}  # DEVICE=cpu FRAMES=20: a dry run of the script on a CPU machine
{
  date -u
  nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv || echo "no nvidia-smi"
  nproc
  python -c "import torch; print('torch', torch.__version__, 'cuda', torch.cuda.is_available())"
  if ! python -c "import imageio_ffmpeg" 2> /dev/null && ! command -v ffmpeg > /dev/null; then
    pip install -q --no-deps --no-index .cache/device/imageio_ffmpeg-*.whl || echo "no ffmpeg: carry .cache/device"
  fi
  python -c "from faceanon.media import ffmpeg_exe; print('ffmpeg', ffmpeg_exe())"
} 2>&1 | tee "$OUT/env.txt"
if python -c "import pytest" 2> /dev/null; then
  timeout 150 python -m pytest -q -p no:cacheprovider -m gpu tests 2>&1 | tail -15 | tee "$OUT/pytest.txt"
else
  echo "pytest is not installed here: skipped" | tee "$OUT/pytest.txt"
fi
timeout 330 python benchmarks/bench_crowd.py --size 1920x1080 --faces 8 --frames "$FRAMES" --keep /tmp/crowd1080 \
  --runs copy,blur,default --faceanon-args "--device $DEVICE" 2>&1 | tee "$OUT/crowd1080.txt"
timeout 120 python benchmarks/bench_pipeline.py --clip /tmp/crowd1080/crowd.mp4 --modes blur,synth --device "$DEVICE" \
  2>&1 | tee "$OUT/stages1080.txt"
