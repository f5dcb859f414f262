"""python3 -m sfgm.sweep evaluate|train ARGS... [--scheduler tcp://HOST:PORT] [--workers N] [--batch K]

`sfgm evaluate` / `sfgm train --seeds` with the work spread over a Dask cluster: each batch of K
evaluation trials, or each training seed, is one task. ARGS are the command's own arguments and
the files written are the ones `sfgm evaluate ARGS` / `sfgm train ARGS` write, byte for byte.
Without --scheduler a distributed.LocalCluster of N worker processes (default: the cores) runs
here. The input files (scenarios, policies) are sent to the workers, which need only the sfgm
package. Finished tasks are kept in OUT.sweep/ so a re-run with the same arguments (after a lost
worker, a Ctrl-C) only runs what is missing; the folder is removed once the outputs are written.
docs/PYTHON.md describes it.
"""
import argparse
import hashlib
import json
import os
import shutil
import sys
import tempfile
import time
import uuid

from . import _sfgm

_OWN_OPTIONS = ("--scheduler", "--workers", "--batch")


# ---- arguments ------------------------------------------------------------------------------


def split_arguments(argv):
    """(command, the command's arguments, this module's options)."""
    parser = argparse.ArgumentParser(prog="python3 -m sfgm.sweep", add_help=False)
    parser.add_argument("command", choices=["evaluate", "train"])
    parser.add_argument("--scheduler", help="tcp://HOST:PORT of a running dask-scheduler")
    parser.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes")
    parser.add_argument("--batch", type=int, default=None, help="evaluate: trials per task")
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0)
    own, rest = parser.parse_known_args(argv)
    if own.workers is not None and own.workers < 1:
        parser.error("--workers must be at least 1")
    if own.batch is not None and own.batch < 1:
        parser.error("--batch must be at least 1")
    return own.command, rest, own


def option_value(args, name):
    """The value of `name VALUE` / `name=VALUE` in args (the last one), or None."""
    value = None
    for i, a in enumerate(args):
        if a == name and i + 1 < len(args):
            value = args[i + 1]
        elif a.startswith(name + "="):
            value = a[len(name) + 1:]
    return value


def without(args, name):
    """args without `name VALUE` / `name=VALUE` (as the CLI's --seeds does for its children)."""
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
        elif a == name:
            skip = True
        elif not a.startswith(name + "="):
            out.append(a)
    return out


# ---- input files, sent to the workers --------------------------------------------------------


def collect_inputs(args, out):
    """{argument: {relative name: bytes}} for every argument that names an existing file or
    folder (the scenarios, policies, ... of this machine), but the output."""
    inputs = {}
    for a in args:
        if a.startswith("-") or a == out or a in inputs or not os.path.exists(a):
            continue
        if os.path.isdir(a):
            inputs[a] = {name: read_bytes(os.path.join(a, name)) for name in sorted(os.listdir(a))
                         if name.endswith(".json") and os.path.isfile(os.path.join(a, name))}
        else:
            inputs[a] = {"": read_bytes(a)}
    return inputs


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def materialise(args, inputs, folder):
    """args with each input argument replaced by a copy of its files under `folder`."""
    mapped = {}
    for k, (arg, files) in enumerate(inputs.items()):
        base = os.path.join(folder, "in%d" % k, os.path.basename(os.path.normpath(arg)) or "input")
        if "" in files:
            os.makedirs(os.path.dirname(base), exist_ok=True)
            write_bytes(base, files[""])
        else:
            os.makedirs(base, exist_ok=True)
            for name, data in files.items():
                write_bytes(os.path.join(base, name), data)
        mapped[arg] = base
    return [mapped.get(a, a) for a in args]


def write_bytes(path, data):
    with open(path, "wb") as f:
        f.write(data)


def publish(path, data):
    """Writes `path` atomically (a temporary file renamed over it)."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".sweep-", dir=folder)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


# ---- tasks (run on the workers) ---------------------------------------------------------------


def relax_malloc_trim():
    """Undo, in this process, the MALLOC_TRIM_THRESHOLD_=65536 that Dask's nanny gives worker
    processes (connect() drops it for a LocalCluster; a dask-worker started by hand still has it).
    With it glibc hands memory back after nearly every episode: `sfgm evaluate` runs 1.7x slower.
    Setting any threshold (the variable, or mallopt) also freezes glibc's mmap threshold at
    128 kB, so every larger block of a trial is a fresh mmap: +12 % CPU (measured on `sfgm
    evaluate --threads 1`, 30 validation scenarios x 4 methods x 3 trials). Both are set here to
    the values glibc's own adjustment reaches: trim at 64 MiB, mmap above 32 MiB."""
    if os.environ.get("MALLOC_TRIM_THRESHOLD_") and not getattr(relax_malloc_trim, "done", False):
        import ctypes
        libc = ctypes.CDLL("libc.so.6")
        libc.mallopt(-1, 64 << 20)  # M_TRIM_THRESHOLD
        libc.mallopt(-3, 32 << 20)  # M_MMAP_THRESHOLD
        relax_malloc_trim.done = True


class Plans:
    """This worker process's planned evaluation (one at a time), kept between the batches of a
    sweep so a batch costs only its trials: a new command (another digest) replaces it."""

    key, plan = None, None

    @classmethod
    def get(cls, args, inputs, key):
        relax_malloc_trim()
        if cls.key != key:
            cls.plan, cls.key = None, None
            with tempfile.TemporaryDirectory(prefix="sfgm-sweep-") as tmp:
                local = materialise(args, inputs, tmp)  # read while planning, not after
                local = without(without(local, "--out"), "--threads")
                cls.plan = _sfgm._PlannedEvaluation(
                    ["evaluate", *local, "--out", os.path.join(tmp, "out"), "--threads", "1"])
            cls.key = key
        return cls.plan


def plan_task(args, inputs, key):
    """Plans `sfgm evaluate ARGS` on this worker ahead of its batches (sent to each worker as the
    sweep starts, while the client plans too): the import of the package and the parsing of the
    inputs are then not in the trials' time. Returns the number of trials."""
    return Plans.get(args, inputs, key).size


def evaluate_task(args, inputs, key, begin, end):
    """Trials [begin, end) of `sfgm evaluate ARGS`, encoded; one thread per task (a worker
    process runs one task at a time, the cluster gives the parallelism)."""
    return Plans.get(args, inputs, key).run(begin, end)


def train_task(args, inputs, seed, out_name):
    """`sfgm train ARGS --seed SEED --out OUT_NAME` in a scratch folder: {suffix: bytes} of the
    files it wrote (the policy, its curves, its validation)."""
    relax_malloc_trim()
    with tempfile.TemporaryDirectory(prefix="sfgm-sweep-") as tmp:
        local = materialise(args, inputs, tmp)
        out = os.path.join(tmp, "out", out_name)
        os.makedirs(os.path.dirname(out))
        _sfgm._run_cli(["train", *local, "--seed", str(seed), "--out", out])
        files = {}
        for suffix in ("", ".curve.csv", ".curve.svg", ".validation.csv"):
            if os.path.exists(out + suffix):
                files[suffix] = read_bytes(out + suffix)
        return files


# ---- kept results -----------------------------------------------------------------------------


class Store:
    """OUT.sweep/: one file per finished task, under a manifest of the arguments; a different
    command starts afresh."""

    def __init__(self, folder, manifest):
        self.folder = folder
        self.manifest = manifest
        path = os.path.join(folder, "manifest.json")
        if os.path.isdir(folder):
            old = None
            if os.path.exists(path):
                with open(path) as f:
                    old = json.load(f)
            if old != manifest:
                print("sweep: %s holds another command's tasks: starting afresh" % folder, file=sys.stderr)
                shutil.rmtree(folder)
        os.makedirs(folder, exist_ok=True)
        if not os.path.exists(path):
            publish(path, json.dumps(manifest, indent=1).encode())

    def path(self, key):
        return os.path.join(self.folder, key + ".task")

    def has(self, key):
        return os.path.exists(self.path(key))

    def load(self, key):
        return read_bytes(self.path(key))

    def save(self, key, data):
        publish(self.path(key), data)

    def remove(self):
        shutil.rmtree(self.folder, ignore_errors=True)


class Progress:
    def __init__(self, what, total, kept):
        self.what, self.total, self.done, self.kept = what, total, kept, kept
        self.start = time.monotonic()
        self.tty = sys.stderr.isatty()
        self.show()

    def step(self):
        self.done += 1
        self.show()

    def show(self):
        line = "sweep: %d/%d %s done (%d kept from an earlier run), %.1f s" % (
            self.done, self.total, self.what, self.kept, time.monotonic() - self.start)
        print(("\r" + line) if self.tty else line, end="" if self.tty else "\n", file=sys.stderr, flush=True)

    def close(self):
        if self.tty:
            print(file=sys.stderr)


def run_tasks(client, store, tasks, what):
    """tasks: [(key, function, args...)]; runs those not kept, keeps each result as it
    arrives, returns {key: result bytes} of all."""
    from distributed import as_completed
    results = {key: store.load(key) for key, *_ in tasks if store.has(key)}
    progress = Progress(what, len(tasks), len(results))
    futures, run = {}, uuid.uuid4().hex[:8]  # a key of this run: a failed run's futures are not reused
    for rank, (key, fn, *args) in enumerate(tasks):
        if key not in results:  # in the order given (the priority), which Dask does not keep by itself
            futures[client.submit(fn, *args, key="sfgm-%s-%s-%s" % (what, key, run), pure=False,
                                  priority=len(tasks) - rank)] = key
    try:
        for future in as_completed(list(futures)):
            key = futures[future]
            results[key] = future.result()
            store.save(key, results[key] if isinstance(results[key], bytes) else encode_files(results[key]))
            progress.step()
    finally:
        progress.close()
    return {k: (v if isinstance(v, bytes) else encode_files(v)) for k, v in results.items()}


def encode_files(files):
    """{suffix: bytes} as one bytes object (json of hex: small files, kept on disk)."""
    return json.dumps({k: v.hex() for k, v in files.items()}).encode()


def decode_files(data):
    return {k: bytes.fromhex(v) for k, v in json.loads(data.decode()).items()}


# ---- the commands -----------------------------------------------------------------------------


def sweep_evaluate(client, args, own, workers):
    out = option_value(args, "--out")
    if not out:
        raise SystemExit("sweep evaluate: --out DIR is required")
    inputs = collect_inputs(args, out)
    shared = client.scatter([inputs], broadcast=True)[0]  # one future: its key is no path
    # The workers plan (import the package, parse the inputs) while the client plans.
    plan_key = hashlib.sha256(json.dumps({"command": ["evaluate"] + args, "inputs": digest(inputs)}).encode()).hexdigest()
    run = uuid.uuid4().hex[:8]
    planned = [client.submit(plan_task, args, shared, plan_key, key="sfgm-plan-%s-%s" % (run, w), workers=[w],
                             pure=False) for w in client.scheduler_info().get("workers", {})]

    def runner(n):
        spans = batch_spans(n, workers, own.batch)
        manifest = {"command": ["evaluate"] + args, "inputs": digest(inputs), "trials": n,
                    "batch": own.batch or "guided"}
        store = Store(out.rstrip("/") + ".sweep", manifest)
        tasks = [("%06d-%06d" % span, evaluate_task, args, shared, plan_key, span[0], span[1]) for span in spans]
        results = run_tasks(client, store, tasks, "batches")
        runner.store = store
        return [results["%06d-%06d" % span] for span in spans]

    _sfgm._evaluate_with(["evaluate", *args], runner)
    client.gather(planned)  # a worker that could not plan has said so in its batches already
    runner.store.remove()


def batch_spans(n, workers, batch=None):
    """[begin, end) of each task's trials. With --batch K, K each. Otherwise guided: each task
    takes 1/(2 x workers) of the trials still unassigned, down to 1/(32 x workers) of them all:
    large tasks first (few round trips), small ones last, so the workers finish together (a
    worker that draws slow trials gets fewer of the small tasks)."""
    if batch:
        return [(b, min(n, b + batch)) for b in range(0, n, batch)]
    smallest = max(1, -(-n // (32 * workers)))
    spans, begin = [], 0
    while begin < n:
        size = max(smallest, -(-(n - begin) // (2 * workers)))
        spans.append((begin, min(n, begin + size)))
        begin += size
    return spans


def digest(inputs):
    h = hashlib.sha256()
    for arg, files in sorted(inputs.items()):
        h.update(arg.encode())
        for name, data in sorted(files.items()):
            h.update(name.encode() + b"\0" + hashlib.sha256(data).digest())
    return h.hexdigest()


def seed_list(text):
    """1-8, 1,3,5 or 2,5-7, as `sfgm train --seeds` reads it."""
    seeds = []
    for part in text.split(","):
        first, _, last = part.partition("-")
        if not first.isdigit() or (last and not last.isdigit()):
            raise SystemExit("sweep train: --seeds: '%s' is not a seed list like 1-8 or 1,4,9-12" % text)
        for s in range(int(first), int(last or first) + 1):
            if s not in seeds:
                seeds.append(s)
    return seeds


def seed_output(out, seed):
    """p.policy -> p.seedS.policy, as `sfgm train --seeds` names them."""
    return out[:-len(".policy")] + ".seed%d.policy" % seed if out.endswith(".policy") and len(out) > 7 \
        else out + ".seed%d" % seed


def sweep_train(client, args, own, workers):
    out, seeds = option_value(args, "--out"), option_value(args, "--seeds")
    if not out or not seeds:
        raise SystemExit("sweep train: --out POLICY and --seeds LIST are required")
    if "--resume" in args:
        raise SystemExit("sweep train: --resume continues one policy file: run `sfgm train --resume` for it")
    base = without(without(without(args, "--seeds"), "--seed"), "--out")
    inputs = collect_inputs(base, out)
    shared = client.scatter([inputs], broadcast=True)[0]  # one future: its key is no path
    store = Store(out + ".sweep", {"command": ["train"] + args, "inputs": digest(inputs)})
    tasks = [("seed%d" % s, train_task, base, shared, s, os.path.basename(seed_output(out, s)))
             for s in seed_list(seeds)]
    results = run_tasks(client, store, tasks, "seeds")
    for s in seed_list(seeds):
        files = decode_files(results["seed%d" % s])
        for suffix in sorted(files, key=lambda x: x == ""):  # the policy last, as sfgm train
            publish(seed_output(out, s) + suffix, files[suffix])
        print("seed %d: done (%s)" % (s, seed_output(out, s)), file=sys.stderr)
    store.remove()


def connect(own):
    """(client, worker count): the --scheduler's cluster, or a LocalCluster here."""
    import dask
    from distributed import Client, LocalCluster
    # The workers' statistical profiler samples every thread 100 times a second: CPU the trials
    # need, for a dashboard nobody reads here.
    dask.config.set({"distributed.worker.profile.enabled": False})
    # Nor the health checks 50 times a second and the memory and system monitors: each process of
    # the cluster (and there are five on a LocalCluster of two) spent 1-3 % of a core on them idle,
    # half that with these intervals (measured with the cluster idle for 5 s).
    dask.config.set({"distributed.admin.tick.interval": "200ms", "distributed.admin.system-monitor.interval": "2s",
                     "distributed.worker.memory.monitor-interval": "1s"})
    # Nor the nanny's MALLOC_TRIM_THRESHOLD_ (relax_malloc_trim says why), for the workers it spawns.
    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    dask.config.set({"distributed.nanny.pre-spawn-environ": environ})
    if own.scheduler:
        client = Client(own.scheduler)
        return client, max(1, len(client.scheduler_info().get("workers", {})))
    workers = own.workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                           host="127.0.0.1")
    return Client(cluster), workers


def main(argv=None):
    command, args, own = split_arguments(sys.argv[1:] if argv is None else argv)
    client, workers = connect(own)
    try:
        (sweep_evaluate if command == "evaluate" else sweep_train)(client, args, own, workers)
    except _sfgm.FileError as e:
        print("sfgm: %s" % e, file=sys.stderr)
        return 1
    except ValueError as e:
        print("%s" % e, file=sys.stderr)
        return 2
    finally:
        cluster = getattr(client, "cluster", None)
        client.close()
        if cluster is not None:
            cluster.close()
    return 0


if __name__ == "__main__":
    # Run the package's own module, not this __main__ copy: the tasks are pickled by name
    # (sfgm.sweep.evaluate_task), which is what the workers import.
    from sfgm import sweep as _sweep
    sys.exit(_sweep.main())
