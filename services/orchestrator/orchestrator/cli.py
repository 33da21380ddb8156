"""The `ovalgrasp` command: up, grasp, demo, decompose, worker, api-key, sim build-suite, sim eval.

Exit codes: 0 done; 2 bad input (an invalid field, a task naming no known object, a file that cannot be read;
argparse's usage errors are 2 as well); 3 a stage unavailable (a stage or the HTTP API behind --url cannot be
reached or keeps failing). Both print one line on stderr, `error: <field or stage>: <why>`, and no traceback;
anything else is a bug and keeps its traceback.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import os
import sys
import time
from pathlib import Path

EXIT_BAD_INPUT = 2
EXIT_UNAVAILABLE = 3

# Domain errors, as "module:Class", looked up in sys.modules rather than imported: an error can only have been
# raised once its module is loaded, and the commands keep their heavy imports lazy. Bad input maps to the field
# it is about (None: its message names the field already, as InvalidInput's "field: problem" does).
BAD_INPUT = {"ovalgrasp.errors:InvalidInput": None,  # UnknownObject derives from it
             "ovalgrasp.registry:UnknownBackend": None,
             "llm_decomposer.core:UnknownTask": "task", "llm_decomposer.validation:DecompositionRejected": "task"}
STAGE_UNAVAILABLE = ("ovalgrasp.errors:StageUnavailable",)  # "stage <name> unavailable: <why>"
DECOMPOSER_UNAVAILABLE = ("llm_decomposer.llm:LLMUnavailable",  # its LLM server, or its embedding model
                          "llm_decomposer.embedding:EmbeddingsUnavailable")


def _read(option: str, path: str) -> bytes:
    """The bytes of an input file; a missing or unreadable one is bad input naming the option."""
    from ovalgrasp.errors import InvalidInput
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise InvalidInput(option, f"cannot read {path}: {exc.strerror or exc}") from None


def _read_json(option: str, path: str):
    from ovalgrasp.errors import InvalidInput
    data = _read(option, path)
    try:
        return json.loads(data)
    except ValueError as exc:  # JSONDecodeError and UnicodeDecodeError both are
        raise InvalidInput(option, f"{path} is not valid JSON ({exc})") from None


def _write(option: str, path: str, data: bytes) -> None:
    from ovalgrasp.errors import InvalidInput
    try:
        Path(path).write_bytes(data)
    except OSError as exc:
        raise InvalidInput(option, f"cannot write {path}: {exc.strerror or exc}") from None


def _load_frame(rgb: str, depth: str, intrinsics: str, camera_pose: str | None):
    from orchestrator.app import build_frame
    pose = _read_json("--camera-pose", camera_pose) if camera_pose else None
    return build_frame(_read("--rgb", rgb), _read("--depth", depth), _read_json("--intrinsics", intrinsics), pose, None)


def _run_local(frame, task: str, target=None):
    from orchestrator.pipeline import run_pipeline
    from orchestrator.stages import LocalStages
    return asyncio.run(run_pipeline(LocalStages(), frame, task, target=target))


def _target(args, shape):
    """The --target / --target-mask hint, checked against the frame (InvalidInput names the option)."""
    from ovalgrasp.wire import target_from
    mask = getattr(args, "target_mask", None)
    return target_from(getattr(args, "target", None), _read("--target-mask", mask) if mask else None, shape,
                       "--target", "--target-mask")


def cmd_grasp(args) -> int:
    if args.url:
        from ovalgrasp.client import OvalGraspClient
        pose = _read_json("--camera-pose", args.camera_pose) if args.camera_pose else None
        if isinstance(pose, dict):
            pose = pose.get("T_world_cam")
        target = _read("--target-mask", args.target_mask) if args.target_mask else args.target
        rgb, depth = _read("--rgb", args.rgb), _read("--depth", args.depth)
        intrinsics = _read_json("--intrinsics", args.intrinsics)
        client = OvalGraspClient(args.url)
        body = client.grasp(rgb, depth, intrinsics, args.task, pose, {"top_k": args.top_k}, target=target)
        overlay = client.artifact(body["request_id"])
    else:
        from orchestrator.app import render_overlay
        from ovalgrasp.codecs import encode_png
        frame = _load_frame(args.rgb, args.depth, args.intrinsics, args.camera_pose)
        result = _run_local(frame, args.task, _target(args, frame.depth.shape))
        body = result.as_json(args.top_k)
        overlay = encode_png(render_overlay(result))
    _write("--out", args.out, overlay)
    print(json.dumps(body, indent=1))
    print(f"overlay written to {args.out}", file=sys.stderr)
    return 0


def cmd_demo(args) -> int:
    from ovalgrasp.sample import SAMPLE_DIR as sample
    meta = json.loads((sample / "task.json").read_text())
    args.rgb, args.depth = str(sample / "rgb.png"), str(sample / "depth.png")
    args.intrinsics, args.camera_pose = str(sample / "intrinsics.json"), str(sample / "camera_pose.json")
    args.task = args.task or meta["task"]
    args.url = None
    start = time.perf_counter()
    rc = cmd_grasp(args)
    print(f"demo: task {args.task!r} on the bundled scene, embedded defaults, {time.perf_counter() - start:.2f} s",
          file=sys.stderr)
    return rc


def cmd_up(args) -> int:
    import signal

    from ovalgrasp.launcher import start_cluster
    from ovalgrasp.service import configure_logging
    configure_logging("launcher")  # its restarts are logged as the services log, one JSON line each
    cluster = start_cluster(http_port=args.port, log_to=None, replicas=dict(args.replicas or []))
    print(json.dumps({"url": cluster.url, "stages": cluster.addresses, "metrics": cluster.metrics}), flush=True)
    print(f"OVAL-Grasp is up: {cluster.url}/docs (Ctrl-C stops every service; one that dies is restarted)",
          file=sys.stderr)
    stop = []
    signal.signal(signal.SIGTERM, lambda *a: stop.append(1))
    try:
        while not stop:
            cluster.supervise()
            time.sleep(0.2)
    except KeyboardInterrupt:
        pass
    finally:
        cluster.stop()
    return 0


def cmd_api_key(args) -> int:
    """A new key and the entry to configure for it (OVALGRASP_API_KEYS or a line of OVALGRASP_API_KEYS_FILE);
    with --hash, the entry for a key read from stdin. The orchestrator stores only the entry."""
    from orchestrator.auth import hash_key, new_key
    if args.hash:
        key = sys.stdin.readline().strip()
        if not key:
            from ovalgrasp.errors import InvalidInput
            raise InvalidInput("stdin", "no key to hash (one line expected)")
        print(f"{hash_key(key)} {args.name or ''}".strip())
        return 0
    key = new_key()
    print(json.dumps({"key": key, "entry": f"{hash_key(key)} {args.name or ''}".strip()}))
    print("give `key` to the client (OVALGRASP_API_KEY); configure `entry` on the orchestrator "
          "(OVALGRASP_API_KEYS, comma-separated, or a line of OVALGRASP_API_KEYS_FILE)", file=sys.stderr)
    return 0


def _key_name(text: str) -> str:
    import re
    if not re.fullmatch(r"[A-Za-z0-9._-]{1,64}", text):
        raise argparse.ArgumentTypeError(f"{text!r}: 1 to 64 letters, digits, '.', '_' or '-'")
    return text


def _replicas(text: str) -> tuple[str, int]:
    """`--replicas segmenter=2` → ("segmenter", 2)."""
    from ovalgrasp.launcher import STAGE_MODULES
    stage, _, n = text.partition("=")
    if stage not in STAGE_MODULES or not n.isdigit() or not 1 <= int(n) <= 16:
        raise argparse.ArgumentTypeError(f"{text!r}: expected STAGE=N, STAGE one of {', '.join(STAGE_MODULES)} "
                                         "and N from 1 to 16")
    return stage, int(n)


def cmd_worker(args) -> int:
    from orchestrator.jobs import serve_workers
    from ovalgrasp.service import configure_logging
    configure_logging("job-worker")
    asyncio.run(serve_workers())
    return 0


def cmd_decompose(args) -> int:
    from llm_decomposer.registry import decomposer_from_settings
    from ovalgrasp.contracts import DecomposerWithCache
    from llm_decomposer.settings import DecomposerSettings
    settings = DecomposerSettings(backend=args.backend, **({"redis_url": args.redis_url} if args.redis_url else {}))
    backend = decomposer_from_settings(settings)
    image = None
    if args.image:
        from ovalgrasp.codecs import decode_rgb, encode_png
        image = encode_png(decode_rgb(_read("--image", args.image), "image"))  # checked, and always PNG
    start = time.perf_counter()
    if isinstance(backend, DecomposerWithCache):
        d, hit = backend.decompose_with_status(args.task, image)
    else:
        d, hit = backend.decompose(args.task, image), False
    print(json.dumps({**d.as_dict(), "backend": backend.name, "model": backend.model, "cache_hit": hit,
                      "latency_s": round(time.perf_counter() - start, 4)}))
    return 0


def cmd_build_suite(args) -> int:
    from tqdm import tqdm

    from sim.suite import build_suite, build_unseen_suite
    build = build_unseen_suite if args.family == "unseen" else build_suite
    start = time.time()
    bar = tqdm(total=1, desc="build-suite")

    def progress(k, n):
        bar.total = n
        bar.n = k
        bar.refresh()
    trials = build(Path(args.out), seed=args.seed, depth_noise=not args.no_depth_noise, progress=progress)
    bar.close()
    kinds = {k: sum(t.kind == k for t in trials) for k in dict.fromkeys(t.kind for t in trials)}
    print(json.dumps({"suite": str(args.out), "trials": len(trials), **kinds, "seconds": round(time.time() - start, 1)}))
    return 0


def cmd_eval(args) -> int:
    from sim.evaluate import run_eval_cli
    summary = run_eval_cli(args.suite, args.out, args.url, args.kinds, args.no_execute, args.ground_truth, args.limit,
                           args.hint)
    print(f"report: {Path(args.out) / 'report.md'}", file=sys.stderr)
    print(json.dumps(summary))
    return 0


def main(argv=None) -> int:
    # stderr carries the command's own lines: no weight-loading bars from transformers (read at its import)
    os.environ.setdefault("HF_HUB_DISABLE_PROGRESS_BARS", "1")
    parser = argparse.ArgumentParser(prog="ovalgrasp", description="Task-oriented grasping (OVAL-Grasp)")
    sub = parser.add_subparsers(dest="command", required=True)

    def grasp_args(p, required: bool):
        p.add_argument("--task", required=required, help="what the grasp is for, e.g. 'pour the tea'")
        p.add_argument("--top-k", type=int, default=5)
        p.add_argument("--out", default="overlay.png", help="where to save the overlay PNG")

    p = sub.add_parser("grasp", help="grasp for one RGB-D frame (in-process, or --url of a running API)")
    p.add_argument("--rgb", required=True)
    p.add_argument("--depth", required=True, help="16-bit PNG (mm) or float32 .npy (m)")
    p.add_argument("--intrinsics", required=True, help="JSON: fx, fy, cx, cy, width, height")
    p.add_argument("--camera-pose", help="JSON 4×4 T_world_cam (optional)")
    p.add_argument("--url", help="HTTP API base URL; in-process when absent")
    hint = p.add_mutually_exclusive_group()
    hint.add_argument("--target", type=float, nargs="+", metavar="PX",
                      help="which object is meant: U V (a pixel on it) or X0 Y0 X1 Y1 (its box)")
    hint.add_argument("--target-mask", metavar="PNG", help="which object is meant: its mask (full-size PNG)")
    grasp_args(p, True)
    p.set_defaults(func=cmd_grasp)

    p = sub.add_parser("demo", help="the main job on the bundled sample scene (embedded defaults, offline)")
    grasp_args(p, False)
    p.set_defaults(func=cmd_demo)

    p = sub.add_parser("up", help="start every service as its own process on loopback")
    p.add_argument("--port", type=int, default=8080)
    p.add_argument("--replicas", type=_replicas, nargs="+", metavar="STAGE=N",
                   help="run N replicas of a stage on their own ports, balanced round-robin, e.g. segmenter=2")
    p.set_defaults(func=cmd_up)

    p = sub.add_parser("api-key", help="make an API key and print it with the hash entry the orchestrator stores")
    p.add_argument("--name", type=_key_name, help="a name for the key, shown in logs and 429s instead "
                   "of it (letters, digits, . _ -)")
    p.add_argument("--hash", action="store_true", help="print the entry of a key read from stdin instead")
    p.set_defaults(func=cmd_api_key)

    p = sub.add_parser("worker", help="run async jobs (POST /v1/jobs) from the Redis queue, without HTTP "
                       "(settings as the orchestrator's: OVALGRASP_JOBS_REDIS_URL, OVALGRASP_JOB_WORKERS, …)")
    p.set_defaults(func=cmd_worker)

    p = sub.add_parser("decompose", help="task → object, desirable and undesirable parts")
    p.add_argument("--task", required=True)
    p.add_argument("--backend", default="knowledge-base", help="knowledge-base | openai | openai-compatible "
                   "(LLM options from OVALGRASP_DECOMPOSER_* variables, e.g. BASE_URL, MODEL, SCHEMA_MODE)")
    p.add_argument("--image", help="RGB image (PNG/JPEG) shown to vision-capable LLMs")
    p.add_argument("--redis-url", help="cache decompositions in Redis, e.g. redis://127.0.0.1:6379/0")
    p.set_defaults(func=cmd_decompose)

    sim = sub.add_parser("sim", help="the simulated evaluation world").add_subparsers(dest="sim_command", required=True)
    p = sim.add_parser("build-suite", help="render the public suite (or --family unseen) to a folder")
    p.add_argument("--out", required=True)
    p.add_argument("--family", choices=["public", "unseen"], default="public",
                   help="unseen: the held-out object family, cameras and backgrounds (sim/objects_unseen.py)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--no-depth-noise", action="store_true")
    p.set_defaults(func=cmd_build_suite)
    p = sim.add_parser("eval", help="run a pipeline over a suite; CSV, Markdown report, JSON summary last")
    p.add_argument("--suite", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--url", help="evaluate a running HTTP API instead of the in-process pipeline")
    p.add_argument("--kinds", nargs="+", default=None,
                   help="trial kinds to run (default: all the suite has; unseen: single clutter lookalike topdown)")
    p.add_argument("--no-execute", action="store_true", help="skip grasp execution in MuJoCo")
    p.add_argument("--limit", type=int, help="only the first N trials of the chosen kinds")
    p.add_argument("--hint", choices=["point", "box", "mask"],
                   help="send each trial's target as a hint (a click on it, its box or its mask)")
    p.add_argument("--ground-truth", nargs="?", const="", default=None, metavar="NOISE",
                   help="use the sim-only ground-truth segmenter, optionally degraded: 'drop=0.2,morph=-2,conf=0.1'")
    p.set_defaults(func=cmd_eval)

    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except Exception as exc:
        failure = _failure(exc)
        if failure is None:
            raise  # a bug: keep the traceback
        code, message = failure
        print(f"error: {' '.join(message.split())}", file=sys.stderr)
        return code


def _loaded(*names: str) -> tuple[type, ...]:
    """The classes named "module:Class" whose modules are loaded (see BAD_INPUT)."""
    found = []
    for name in names:
        module, cls = name.split(":")
        if module in sys.modules and hasattr(sys.modules[module], cls):
            found.append(getattr(sys.modules[module], cls))
    return tuple(found)


def _failure(exc: Exception) -> tuple[int, str] | None:
    """(exit code, message) for bad input or an unavailable stage; None for anything else."""
    httpx = sys.modules.get("httpx")
    if httpx is not None and isinstance(exc, httpx.HTTPStatusError):
        return _http_failure(exc.response)
    if httpx is not None and isinstance(exc, (httpx.UnsupportedProtocol, httpx.InvalidURL)):
        return EXIT_BAD_INPUT, f"--url: {exc}"
    if httpx is not None and isinstance(exc, httpx.TransportError):  # refused, timed out, reset
        return EXIT_UNAVAILABLE, f"API at {exc.request.url} unavailable: {type(exc).__name__}: {exc}"
    if isinstance(exc, _loaded(*STAGE_UNAVAILABLE)):
        return EXIT_UNAVAILABLE, str(exc)
    if isinstance(exc, _loaded(*DECOMPOSER_UNAVAILABLE)):
        return EXIT_UNAVAILABLE, f"stage decompose unavailable: {exc}"
    for name, field in BAD_INPUT.items():
        if isinstance(exc, _loaded(name)):
            return EXIT_BAD_INPUT, f"{field}: {exc}" if field else str(exc)
    if isinstance(exc, _loaded("pydantic_core:ValidationError")):  # settings from OVALGRASP_* variables
        first = exc.errors()[0]
        where = ".".join([exc.title, *map(str, first["loc"])])
        return EXIT_BAD_INPUT, f"{where}: {first['msg']}"
    if isinstance(exc, (FileNotFoundError, IsADirectoryError, NotADirectoryError, PermissionError)):
        return EXIT_BAD_INPUT, f"{exc.filename}: {exc.strerror}"
    return None


def _http_failure(response) -> tuple[int, str]:
    """The API's answer to a rejected request: 4xx names the field (detail[0].field), 503 the stage."""
    try:
        body = response.json()
    except ValueError:
        body = {}
    detail = body.get("detail", response.reason_phrase) if isinstance(body, dict) else response.reason_phrase
    if isinstance(detail, list) and detail and isinstance(detail[0], dict):
        first = detail[0]
        field = first.get("field") or ".".join(map(str, first.get("loc", ())))
        detail = f"{field}: {first.get('msg', '')}" if field else first.get("msg", "")
    message = f"{detail} (HTTP {response.status_code} from {response.request.url})"
    return (EXIT_BAD_INPUT if response.status_code < 500 else EXIT_UNAVAILABLE), message


if __name__ == "__main__":
    sys.exit(main())
