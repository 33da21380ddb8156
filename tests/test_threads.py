"""Each stage process pins its math-library pools (ovalgrasp.threads), so that the segmenter and the proposer
running side by side do not start one thread per core per library."""
import json
import os
import subprocess
import sys

import pytest

PROBE = """
import json, numpy, cv2
from threadpoolctl import threadpool_info
from ovalgrasp.threads import pin_threads
n = pin_threads()
import torch  # loaded after pinning: its pool follows the environment
print(json.dumps({"n": n, "blas": sorted({i["num_threads"] for i in threadpool_info()}), "cv2": cv2.getNumThreads(),
                  "torch": torch.get_num_threads()}))
"""


def _probe(script=PROBE, **env):
    clean = {k: v for k, v in os.environ.items() if k not in ("OVALGRASP_THREADS", "OMP_NUM_THREADS",
                                                             "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}
    out = subprocess.run([sys.executable, "-c", script], env={**clean, **env}, capture_output=True, text=True)
    return out


def test_every_pool_follows_the_setting():
    out = _probe(OVALGRASP_THREADS="1")
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert got == {"n": 1, "blas": [1], "cv2": 1, "torch": 1}


def test_the_default_is_half_the_cores():
    got = json.loads(_probe().stdout)
    assert got["n"] == max(1, (os.cpu_count() or 1) // 2) and got["blas"] == [got["n"]]


@pytest.mark.parametrize("bad", ["0", "-2", "two", "1.5"])
def test_a_bad_setting_is_refused_by_name(bad):
    out = _probe(OVALGRASP_THREADS=bad)
    assert out.returncode != 0 and "OVALGRASP_THREADS must be a positive integer" in out.stderr


LOAD_PROBE = """
import json, os
import segmenter.geometric  # a service module: its package imports ovalgrasp before numpy loads
from threadpoolctl import threadpool_info
print(json.dumps({"blas": sorted({i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}),
                  "omp": os.environ.get("OMP_NUM_THREADS")}))
"""


def test_pools_start_at_the_share_when_a_service_loads_without_pinning():
    out = _probe(LOAD_PROBE, OVALGRASP_THREADS="1")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout) == {"blas": [1], "omp": "1"}
    # A value the user set for a library stands.
    assert json.loads(_probe(LOAD_PROBE, OVALGRASP_THREADS="1", OMP_NUM_THREADS="2").stdout)["omp"] == "2"


def test_a_library_variable_the_user_set_stands_after_pinning():
    script = ("import os\nfrom ovalgrasp.threads import pin_threads\npin_threads()\n"
              "print(os.environ['OMP_NUM_THREADS'], os.environ['OPENBLAS_NUM_THREADS'])")
    out = _probe(script, OVALGRASP_THREADS="1", OMP_NUM_THREADS="2")
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["2", "1"]
