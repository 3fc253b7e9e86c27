#!/usr/bin/env python3
"""Reruns the scenarios every published figure comes from, and renders the docs from the data.

    scripts/results.py run    [--family F ...] [--entry F/E ...] [--jobs N] [--shard i/n] [--force] [--guard-only]
    scripts/results.py render [--check]
    scripts/results.py guard  [--family F ...] [--jobs N] [--data DIR]
    scripts/results.py status [--family F ...]

What runs is `results/families.yaml`: families of entries, each a scenario file,
its seeds and its sweep options. `run` runs every (entry, seed) that is stale --
its key (the hash of what the tactus binary loads, its revision field blanked, the
hash of every input file, the scenario, the options and the seed) differs from
the one recorded -- `--jobs` at a time, and writes `results/data/FAMILY/ENTRY.json`
after every finished seed, so it can be stopped and resumed. `--shard i/n` runs
only the i-th of every n runs, fresh or not (a job array; docs/results-data.md).
`render` rewrites the generated blocks of docs/results.md and README.md from the
data (`--check`: exit 1 if that would change them). `guard` reruns each family's
`guard` seeds and compares their figures with the data within the tolerances of
families.yaml (the CI test `results_guard`). `status` lists what is stale.
"""
import argparse
import concurrent.futures as cf
import copy
import datetime
import fcntl
import hashlib
import json
import math
import os
import platform
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCH = 0.0254
REVISION_MARKER = b"@tactus-revision@"
REVISION_WIDTH = 64  # cmake/BuildInfo.cmake
SHF_ALLOC, SHT_NOBITS = 0x2, 8  # ELF section flag and type (.bss has no bytes in the file)


def fail(msg):
    sys.exit(f"results: {msg}")


# ---------------------------------------------------------------- families


def load_families(path):
    """families.yaml, validated: (families with their entries expanded and given
    defaults, the guard's tolerances, the README's rows)."""
    rel = os.path.relpath(path, ROOT)
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail(f"{rel}: {e}")
    if not isinstance(doc, dict) or not isinstance(doc.get("families"), dict):
        fail(f"{rel}: expected a mapping with 'families'")
    tol = doc.get("tolerances", {})
    for k in tol:
        if k not in DEFAULT_TOLERANCES:
            fail(f"{rel}: tolerances.{k}: unknown (known: {', '.join(DEFAULT_TOLERANCES)})")
    tolerances = {**DEFAULT_TOLERANCES, **tol}
    families = {}
    for name, fam in doc["families"].items():
        where = f"{rel}: families.{name}"
        if not isinstance(fam, dict) or not isinstance(fam.get("entries"), list):
            fail(f"{where}: expected 'entries' (a list)")
        unknown = set(fam) - {"title", "entries", "guard"}
        if unknown:
            fail(f"{where}: unknown key(s) {sorted(unknown)}")
        entries = {}
        for i, e in enumerate(fam["entries"]):
            for entry in expand_entry(e, f"{where}.entries[{i}]"):
                if entry["id"] in entries:
                    fail(f"{where}: entry id '{entry['id']}' twice")
                entry["family"] = name
                entries[entry["id"]] = entry
        guard = []
        for i, g in enumerate(fam.get("guard", [])):
            gw = f"{where}.guard[{i}]"
            if not isinstance(g, dict) or g.get("entry") not in entries:
                fail(f"{gw}: expected {{entry: ID, seed: S}} with ID an entry of the family")
            e = entries[g["entry"]]
            seed = int(g.get("seed", e["seeds"][0]))
            if seed not in e["seeds"]:
                fail(f"{gw}: seed {seed} is not one of entry '{e['id']}''s seeds")
            guard.append((e["id"], seed))
        families[name] = {"title": fam.get("title", name), "entries": entries, "guard": guard}
    unknown = {k for k in doc if not str(k).startswith("x-")} - {"tolerances", "families", "readme"}
    if unknown:
        fail(f"{rel}: unknown key(s) {sorted(unknown)}")
    readme = doc.get("readme", [])
    for i, r in enumerate(readme):
        fam, _, eid = str(r.get("entry", "")).partition("/")
        if fam not in families or eid not in families[fam]["entries"]:
            fail(f"{rel}: readme[{i}].entry: '{r.get('entry')}' is not FAMILY/ENTRY of a family here")
        if r.get("show") not in ("sweep", "rotation", "seed_rotation", "calibration", "outcome", "lift") or not r.get("capability"):
            fail(f"{rel}: readme[{i}]: needs 'capability' and 'show' (sweep, rotation, seed_rotation, calibration, outcome, lift)")
    return families, tolerances, readme


OPTION_FLAGS = {"zero_offset_deg": "--zero-offset-deg", "pad_noise_sigma_v": "--pad-noise-sigma-v"}


def expand_entry(e, where):
    if not isinstance(e, dict):
        fail(f"{where}: expected a mapping")
    unknown = set(e) - {"id", "scenario", "scenarios", "seeds", "options", "title", "patch", "config_patch"}
    if unknown:
        fail(f"{where}: unknown key(s) {sorted(unknown)}")
    if ("scenario" in e) == ("scenarios" in e):
        fail(f"{where}: give exactly one of 'scenario' (a file) or 'scenarios' (a folder)")
    options = e.get("options", {}) or {}
    patch = e.get("patch")
    if patch is not None and (not isinstance(patch, dict) or "scenarios" in e):
        fail(f"{where}.patch: expected a mapping, on an entry with one 'scenario'")
    config_patch = e.get("config_patch")
    if config_patch is not None:
        if not isinstance(config_patch, dict) or "scenarios" in e:
            fail(f"{where}.config_patch: expected a mapping of config files to patches, on an entry with one 'scenario'")
        for name, v in config_patch.items():
            if not isinstance(v, dict) or not os.path.isfile(os.path.join(ROOT, "config", str(name))):
                fail(f"{where}.config_patch.{name}: expected a file under config/ and a mapping to merge into it")
    for k, v in options.items():
        if k not in OPTION_FLAGS or not isinstance(v, (int, float)):
            fail(f"{where}.options.{k}: unknown or not a number (known: {', '.join(OPTION_FLAGS)})")
    if "scenarios" in e:
        folder = os.path.join(ROOT, e["scenarios"])
        if not os.path.isdir(folder):
            fail(f"{where}.scenarios: '{e['scenarios']}' is not a folder")
        files = sorted(f for f in os.listdir(folder) if f.endswith(".yaml"))
        paths = [os.path.join(e["scenarios"], f) for f in files]
    else:
        paths = [e["scenario"]]
    out = []
    for p in paths:
        full = os.path.join(ROOT, p)
        if not os.path.isfile(full):
            fail(f"{where}: scenario '{p}' does not exist")
        seeds = parse_seeds(e["seeds"], where) if "seeds" in e else [scenario_seed(full)]
        eid = e["id"] if "scenario" in e and "id" in e else os.path.splitext(os.path.basename(p))[0]
        out.append({"id": eid, "scenario": p, "seeds": seeds, "options": dict(options),
                    "title": e.get("title", ""), "patch": patch, "config_patch": config_patch})
    return out


def parse_seeds(text, where):
    seeds = []
    for item in str(text).split(","):
        m = re.fullmatch(r"\s*(\d+)(?:-(\d+))?\s*", item)
        if not m:
            fail(f"{where}.seeds: '{text}' is not a seed list (e.g. 1-20,25)")
        lo, hi = int(m.group(1)), int(m.group(2) or m.group(1))
        seeds += range(lo, hi + 1)
    if len(set(seeds)) != len(seeds):
        fail(f"{where}.seeds: '{text}' lists a seed twice")
    return seeds


def scenario_seed(path):
    with open(path) as f:
        doc = yaml.safe_load(f) or {}
    return int(doc.get("seed", 1))


# ---------------------------------------------------------------- hashes


def elf_sections(data):
    """(name, flags, type, address, size, contents) of each section of a little-endian
    ELF64 file."""
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise ValueError("not a little-endian 64-bit ELF file")
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    heads = [struct.unpack_from("<IIQQQQ", data, shoff + k * shentsize) for k in range(shnum)]
    names = heads[shstrndx][4]
    out = []
    for name, typ, flags, addr, off, size in heads:
        end = data.index(b"\0", names + name)
        body = b"" if typ == SHT_NOBITS else bytes(data[off:off + size])
        out.append((data[names + name:end].decode(), flags, typ, addr, size, body))
    return out


def binary_hash(path):
    """SHA-256 of what the binary loads: its allocated sections (name, address, size,
    contents), with the revision field blanked and without the GNU build id. The same
    sources built at two commits, or in two clones, hash the same; the debug info
    (which names the build's paths, and differs with ccache's history) is left out."""
    with open(path, "rb") as f:
        data = bytearray(f.read())
    i = data.find(REVISION_MARKER)
    if i < 0:
        fail(f"{path}: no revision field (built before cmake/BuildInfo.cmake had one?)")
    while i >= 0:
        start = i + len(REVISION_MARKER)
        data[start:start + REVISION_WIDTH] = bytes(REVISION_WIDTH)
        i = data.find(REVISION_MARKER, start)
    try:
        sections = elf_sections(data)
    except (ValueError, struct.error, IndexError) as e:
        fail(f"{path}: cannot read its ELF sections ({e})")
    h = hashlib.sha256()
    for name, flags, typ, addr, size, body in sections:
        if not flags & SHF_ALLOC or name == ".note.gnu.build-id":
            continue
        h.update(f"{name}\0{typ}\0{addr}\0{size}\0".encode())
        h.update(body)
    return h.hexdigest()


def inputs_hash():
    """SHA-256 over every file a run may read besides its scenario: config/ (but
    config/scenarios/) and models/, path and content."""
    h = hashlib.sha256()
    for top in ("config", "models"):
        for d, dirs, files in os.walk(os.path.join(ROOT, top)):
            dirs.sort()
            rel = os.path.relpath(d, ROOT)
            if rel == os.path.join("config", "scenarios") or rel.startswith(os.path.join("config", "scenarios") + os.sep):
                dirs[:] = []
                continue
            for f in sorted(files):
                p = os.path.join(d, f)
                h.update(os.path.relpath(p, ROOT).encode() + b"\0")
                with open(p, "rb") as fh:
                    h.update(hashlib.sha256(fh.read()).digest())
    return h.hexdigest()


def file_hash(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_key(binary, inputs, entry, seed):
    fields = {"binary": binary, "inputs": inputs, "scenario": entry["scenario"],
              "scenario_sha256": file_hash(os.path.join(ROOT, entry["scenario"])),
              "options": entry["options"], "seed": seed}
    for k in ("patch", "config_patch"):
        if entry.get(k) is not None:
            fields[k] = entry[k]
    text = json.dumps(fields, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


# ---------------------------------------------------------------- one run


def figures(summary):
    """What the data keeps of a summary: everything a published figure reads."""
    keep = ("outcome", "failed_step", "reason", "success", "object", "calibration",
            "reconfigurations", "compliance", "max_pad_force_n", "max_finger_normal_force_n",
            "sim_time_s", "final_state", "faults")
    f = {k: summary.get(k) for k in keep if k in summary}
    if isinstance(f.get("calibration"), dict):  # its per-joint matrices are not published
        f["calibration"] = {k: v for k, v in f["calibration"].items()
                            if not (isinstance(v, list) and v and isinstance(v[0], list))}
    f["steps"] = [{"name": s.get("name"), "result": s.get("result")} for s in summary.get("steps", [])]
    f["git_revision"] = summary.get("provenance", {}).get("git_revision")
    return f


def merged(base, patch):
    """`base` with `patch` merged in: mappings key by key, anything else replaced."""
    if not isinstance(base, dict) or not isinstance(patch, dict):
        return copy.deepcopy(patch)
    out = dict(base)
    for k, v in patch.items():
        out[k] = merged(base.get(k), v) if k in base else copy.deepcopy(v)
    return out


def patched_config(entry, out_dir):
    """A copy of config/ (without its scenarios) in `out_dir` with the entry's
    `config_patch` merged into the files it names, models/ linked beside it so that
    the copy's relative paths hold; returns the copy's root."""
    root = os.path.join(out_dir, "config")
    if os.path.isdir(root):
        shutil.rmtree(root)
    shutil.copytree(os.path.join(ROOT, "config"), root, ignore=lambda d, names:
                    ["scenarios"] if os.path.abspath(d) == os.path.join(ROOT, "config") else [])
    models = os.path.join(out_dir, "models")
    if not os.path.lexists(models):
        os.symlink(os.path.join(ROOT, "models"), models)
    for name, patch in entry["config_patch"].items():
        path = os.path.join(root, name)
        with open(path) as f:
            doc = yaml.safe_load(f)
        with open(path, "w") as f:
            f.write(f"# config/{name} with results/families.yaml's config_patch of {entry['family']}/{entry['id']}\n")
            yaml.safe_dump(merged(doc, patch), f, sort_keys=False)
    return root


def scenario_file(entry, out_dir):
    """The file a run reads: the entry's scenario, or a variant of it with the entry's
    `patch` merged in, written into `out_dir` (its daemon_config made absolute, and
    pointed at a patched copy of config/ when the entry has a `config_patch`)."""
    path = os.path.join(ROOT, entry["scenario"])
    if entry.get("patch") is None and entry.get("config_patch") is None:
        return path
    with open(path) as f:
        doc = yaml.safe_load(f)
    doc = merged(doc, entry.get("patch") or {})
    if "daemon_config" in doc and not os.path.isabs(doc["daemon_config"]):
        doc["daemon_config"] = os.path.normpath(os.path.join(os.path.dirname(path), doc["daemon_config"]))
    if entry.get("config_patch") is not None:
        daemon = os.path.relpath(doc.get("daemon_config", ""), os.path.join(ROOT, "config"))
        if daemon.startswith(".."):
            fail(f"{entry['family']}/{entry['id']}: config_patch needs the scenario's daemon_config under config/")
        doc["daemon_config"] = os.path.join(patched_config(entry, out_dir), daemon)
    variant = os.path.join(out_dir, "scenario.yaml")
    with open(variant, "w") as f:
        f.write(f"# {entry['scenario']} with results/families.yaml's patches of {entry['family']}/{entry['id']}\n")
        yaml.safe_dump(doc, f, sort_keys=False)
    return variant


def run_one(tactus, entry, seed, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    cmd = [tactus, "scenario", scenario_file(entry, out_dir), "--seed", str(seed),
           "--json", "--out", out_dir, "--no-csv", "--quiet"]
    for k, v in sorted(entry["options"].items()):
        cmd += [OPTION_FLAGS[k], repr(float(v))]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    wall = time.monotonic() - t0
    run = {"seed": seed, "exit_code": p.returncode, "wall_time_s": round(wall, 2)}
    try:
        run.update(figures(json.loads(p.stdout)))
    except json.JSONDecodeError:
        run["outcome"] = "crashed" if p.returncode < 0 else "error"
        run["reason"] = (p.stderr.strip().splitlines() or ["no output"])[-1]
    return run


# ---------------------------------------------------------------- data files


def data_path(data_dir, entry):
    return os.path.join(data_dir, entry["family"], entry["id"] + ".json")


def recorded(data_dir, entry):
    """An entry's recorded runs by seed ({} before its first)."""
    return {r["seed"]: r for r in (load_data(data_dir, entry) or {}).get("runs", [])}


def load_data(data_dir, entry):
    try:
        with open(data_path(data_dir, entry)) as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except json.JSONDecodeError as e:
        fail(f"{data_path(data_dir, entry)}: {e}")


def machine():
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            m = re.search(r"model name\s*:\s*(.*)", f.read())
            cpu = m.group(1).strip() if m else cpu
    except OSError:
        pass
    osname = platform.platform()
    try:
        with open("/etc/os-release") as f:
            m = re.search(r'PRETTY_NAME="([^"]*)"', f.read())
            osname = m.group(1) if m else osname
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "os": osname}


def build_dir(tactus):
    """The build tree of a tactus binary (BUILD/apps/tactus/tactus)."""
    return os.path.dirname(os.path.dirname(os.path.dirname(tactus)))


def build_type(tactus):
    cache = os.path.join(build_dir(tactus), "CMakeCache.txt")
    try:
        with open(cache) as f:
            m = re.search(r"^CMAKE_BUILD_TYPE:STRING=(.*)$", f.read(), re.M)
            return m.group(1) if m else "unknown"
    except OSError:
        return "unknown"


def aggregate(runs, total):
    """The sweep figures over an entry's runs (absent seeds are counted as not run)."""
    deg = 180.0 / math.pi
    ran = [r for r in runs if "object" in r]
    succ = sum(1 for r in runs if (r.get("success") or {}).get("passed"))
    held = [r for r in ran if r.get("outcome") == "completed" and not r["object"].get("dropped")]
    errs = [r["object"]["rotation_error_rad"] * deg for r in held  # of the runs that completed, held
            if r["object"].get("rotation_error_rad") is not None]
    a = {"seeds": total, "measured": len(runs), "successes": succ,
         "success_wilson95": list(wilson(succ, len(runs))),  # over the seeds measured
         "completed": sum(1 for r in ran if r.get("outcome") == "completed"),
         "dropped": sum(1 for r in ran if r["object"].get("dropped")),
         "completed_held": len(held),
         "faulted": sum(1 for r in ran if r.get("outcome") != "completed" and not r["object"].get("dropped")),
         "wall_time_s": quantiles([r["wall_time_s"] for r in runs], total=True),
         "sim_time_s": quantiles([r["sim_time_s"] for r in ran if r.get("sim_time_s") is not None])}
    if errs:
        mean = sum(errs) / len(errs)
        a["error_deg"] = {"n": len(errs), "mean": mean,
                          "sd": math.sqrt(sum((e - mean) ** 2 for e in errs) / (len(errs) - 1)) if len(errs) > 1 else 0.0,
                          "min": min(errs), "max": max(errs),
                          "abs_median": nearest_rank([abs(e) for e in errs], 0.5),
                          "abs_p95": nearest_rank([abs(e) for e in errs], 0.95)}
    return a


def wilson(k, n, z=1.959963984540054):
    if n <= 0:
        return 0.0, 1.0
    p, z2 = k / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z / (1 + z2 / n) * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def nearest_rank(values, q):
    v = sorted(values)
    return v[min(max(math.ceil(q * len(v)), 1), len(v)) - 1] if v else None


def quantiles(values, total=False):
    q = {"n": len(values)}
    if values:
        q.update(p50=nearest_rank(values, 0.5), p90=nearest_rank(values, 0.9), max=max(values))
        if total:
            q["total"] = round(sum(values), 1)
    return q


def record(data_dir, entry, run, meta):
    """Adds one finished run to its entry's data file. Under a lock on the file, read
    again first: several processes (shards of a job array) may write one entry."""
    path = data_path(data_dir, entry)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        runs = recorded(data_dir, entry)
        runs[run["seed"]] = run
        write_data(data_dir, entry, runs, meta)


def write_data(data_dir, entry, runs_by_seed, meta):
    runs = [runs_by_seed[s] for s in entry["seeds"] if s in runs_by_seed]
    doc = {"family": entry["family"], "id": entry["id"], "scenario": entry["scenario"],
           "seeds": compact_seeds(entry["seeds"]), "options": entry["options"],
           "measured": meta, "aggregate": aggregate(runs, len(entry["seeds"])), "runs": runs}
    path = data_path(data_dir, entry)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1, sort_keys=False)
        f.write("\n")
    os.replace(tmp, path)  # a stopped run never leaves half a file


def compact_seeds(seeds):
    parts, i = [], 0
    while i < len(seeds):
        j = i
        while j + 1 < len(seeds) and seeds[j + 1] == seeds[j] + 1:
            j += 1
        parts.append(str(seeds[i]) if i == j else f"{seeds[i]}-{seeds[j]}")
        i = j + 1
    return ",".join(parts)


# ---------------------------------------------------------------- commands


def select(families, names):
    for n in names:
        if n not in families:
            fail(f"no family '{n}' in results/families.yaml (have: {', '.join(families)})")
    return {n: families[n] for n in names} if names else dict(families)  # in the order given


def stale_tasks(fams, data_dir, binary, inputs, force, guard_only=False, shard=None, only=()):
    """The (entry, seed, key) runs to do. With shard (i, n): the k-th run of the whole
    list (fresh or not, in families.yaml order) belongs to shard k mod n + 1, so the
    shards of a job array split the same list whenever each starts."""
    tasks, fresh, k = [], 0, -1
    for fam in fams.values():
        for entry in fam["entries"].values():
            have = recorded(data_dir, entry)
            for seed in entry["seeds"]:
                if guard_only and (entry["id"], seed) not in fam["guard"]:
                    continue
                if only and f"{entry['family']}/{entry['id']}" not in only:
                    continue
                k += 1
                if shard and k % shard[1] != shard[0] - 1:
                    continue
                key = run_key(binary, inputs, entry, seed)
                if not force and have.get(seed, {}).get("key") == key:
                    fresh += 1
                else:
                    tasks.append((entry, seed, key))
    return tasks, fresh


def cmd_run(args, families):
    fams = select(families, args.family)
    tactus = os.path.abspath(args.tactus)
    if not os.access(tactus, os.X_OK):
        fail(f"{args.tactus} is not an executable (build first: make build)")
    binary, inputs = binary_hash(tactus), inputs_hash()
    for ref in args.entry:
        fam, _, eid = ref.partition("/")
        if fam not in families or eid not in families[fam]["entries"]:
            fail(f"--entry '{ref}': not FAMILY/ENTRY of results/families.yaml")
    if args.entry:
        fams = select(families, sorted({r.split("/")[0] for r in args.entry}))
    tasks, fresh = stale_tasks(fams, args.data, binary, inputs, args.force, args.guard_only, args.shard,
                               set(args.entry))
    print(f"results: {len(tasks)} run(s) to do, {fresh} fresh, families {', '.join(fams)}; "
          f"{args.jobs} at once", file=sys.stderr)
    if not tasks:
        return 0
    meta_common = {"build_type": build_type(tactus), "machine": machine(), "binary_sha256": binary,
                   "inputs_sha256": inputs}
    cache = os.path.join(build_dir(tactus), "results-runs")
    t0, done, failed = time.monotonic(), 0, 0

    def work(task):
        entry, seed, key = task
        run = run_one(tactus, entry, seed, os.path.join(cache, entry["family"], entry["id"], f"seed-{seed}"))
        run["key"] = key
        run["measured_on"] = datetime.date.today().isoformat()
        return entry, seed, run

    with cf.ThreadPoolExecutor(args.jobs) as ex:
        futs = [ex.submit(work, t) for t in tasks]
        try:
            for fut in cf.as_completed(futs):
                entry, seed, run = fut.result()  # recorded here, by this thread alone
                done += 1
                failed += run.get("outcome") in ("crashed", "error")
                record(args.data, entry, run, meta_common)
                eta = (time.monotonic() - t0) / done * (len(tasks) - done)
                rot = (run.get("object") or {}).get("rotation_about_axis_rad")
                print(f"[{done}/{len(tasks)}] {entry['family']}/{entry['id']} seed {seed}: "
                      f"{run.get('outcome')}"
                      f"{'' if rot is None else f', {math.degrees(rot):.2f} deg'} "
                      f"in {run['wall_time_s']:.0f} s; ETA {eta / 60:.1f} min", file=sys.stderr)
        except KeyboardInterrupt:
            for f in futs:
                f.cancel()
            print("results: interrupted; finished seeds are kept, rerun to resume", file=sys.stderr)
            return 130
    print(f"results: {done} run(s) in {(time.monotonic() - t0) / 60:.1f} min, {failed} without a summary",
          file=sys.stderr)
    return 1 if failed else 0


def cmd_status(args, families):
    fams = select(families, args.family)
    tactus = os.path.abspath(args.tactus)
    binary = binary_hash(tactus) if os.access(tactus, os.X_OK) else None
    inputs = inputs_hash()
    for name, fam in fams.items():
        for entry in fam["entries"].values():
            have = recorded(args.data, entry)
            keys = [run_key(binary, inputs, entry, s) for s in entry["seeds"]] if binary else []
            fresh = sum(1 for s, k in zip(entry["seeds"], keys) if have.get(s, {}).get("key") == k)
            wall = sum(r.get("wall_time_s", 0) for r in have.values())
            print(f"{name}/{entry['id']}: {len(have)}/{len(entry['seeds'])} seeds recorded, "  # noqa
                  f"{fresh} fresh for this binary and inputs; {wall / 60:.1f} min of wall time recorded")
    return 0


DEFAULT_TOLERANCES = {"rotation_deg": 0.05, "translation_in": 0.005, "sim_time_s": 0.5}


def compare(rec, new, tol):
    """Differences of the figures the docs publish, beyond the tolerances."""
    diffs = []
    for k in ("outcome", "final_state"):
        if rec.get(k) != new.get(k):
            diffs.append(f"{k}: recorded {rec.get(k)!r}, now {new.get(k)!r}")
    if (rec.get("success") or {}).get("passed") != (new.get("success") or {}).get("passed"):
        diffs.append(f"success: recorded {(rec.get('success') or {}).get('passed')}, now "
                     f"{(new.get('success') or {}).get('passed')}")
    ro, no = rec.get("object") or {}, new.get("object") or {}
    if ro.get("dropped") != no.get("dropped"):
        diffs.append(f"dropped: recorded {ro.get('dropped')}, now {no.get('dropped')}")
    for k in ("rotation_about_axis_rad", "rotation_error_rad", "off_axis_rotation_rad"):
        a, b = ro.get(k), no.get(k)
        if (a is None) != (b is None) or (a is not None and abs(math.degrees(a - b)) > tol["rotation_deg"]):
            diffs.append(f"{k}: recorded {fmt_deg(a)}, now {fmt_deg(b)} (tolerance {tol['rotation_deg']} deg)")
    a, b = ro.get("translation_m"), no.get("translation_m")
    if a and b and max(abs(x - y) for x, y in zip(a, b)) / INCH > tol["translation_in"]:
        diffs.append(f"translation_m: recorded {a}, now {b} (tolerance {tol['translation_in']} in)")
    if (rec.get("reconfigurations") or {}) != (new.get("reconfigurations") or {}):
        diffs.append(f"reconfigurations: recorded {rec.get('reconfigurations')}, now {new.get('reconfigurations')}")
    a, b = rec.get("sim_time_s"), new.get("sim_time_s")
    if (a is None) != (b is None) or (a is not None and abs(a - b) > tol["sim_time_s"]):
        diffs.append(f"sim_time_s: recorded {a}, now {b} (tolerance {tol['sim_time_s']} s)")
    return diffs


def fmt_deg(rad):
    return "none" if rad is None else f"{math.degrees(rad):.3f} deg"


def cmd_guard(args, families, tolerances):
    fams = select(families, args.family)
    tactus = os.path.abspath(args.tactus)
    if not os.access(tactus, os.X_OK):
        fail(f"{args.tactus} is not an executable")
    todo = []
    for name, fam in fams.items():
        if not fam["guard"]:
            fail(f"family '{name}' has no guard seed (results/families.yaml)")
        for eid, seed in fam["guard"]:
            entry = fam["entries"][eid]
            rec = recorded(args.data, entry).get(seed)
            if rec is None:
                fail(f"{name}/{eid} seed {seed}: no recorded result in {data_path(args.data, entry)} "
                     f"(make results FAMILY={name})")
            todo.append((entry, seed, rec))
    bad = 0
    with tempfile.TemporaryDirectory() as tmp, cf.ThreadPoolExecutor(args.jobs) as ex:
        futs = {ex.submit(run_one, tactus, e, s, os.path.join(tmp, f"{e['family']}-{e['id']}-{s}")): (e, s, r)
                for e, s, r in todo}
        for fut in cf.as_completed(futs):
            entry, seed, rec = futs[fut]
            diffs = compare(rec, fut.result(), tolerances)
            where = f"{entry['family']}/{entry['id']} seed {seed}"
            if diffs:
                bad += 1
                print(f"{where}: CHANGED against {data_path(os.path.relpath(args.data, ROOT), entry)} "
                      f"(measured at {rec.get('git_revision')}):", file=sys.stderr)
                for d in diffs:
                    print(f"  {d}", file=sys.stderr)
            else:
                print(f"{where}: as recorded (at {rec.get('git_revision')})", file=sys.stderr)
    print(f"results guard: {len(todo) - bad} as recorded, {bad} changed", file=sys.stderr)
    if bad:
        print("A result changed. If on purpose, regenerate it and commit the data with the diff of "
              "its figures: make results FAMILY=<family>", file=sys.stderr)
    return 1 if bad else 0


def main():
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `status | head` ends quietly
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["run", "render", "guard", "status"])
    ap.add_argument("--family", action="append", default=[], help="only this family (repeatable)")
    ap.add_argument("--entry", action="append", default=[], help="run: only this FAMILY/ENTRY (repeatable)")
    ap.add_argument("--tactus", default=os.path.join(ROOT, "build/apps/tactus/tactus"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--shard", help="run: only the i-th of every n runs of the list, the stale ones of them (i/n)")
    ap.add_argument("--force", action="store_true", help="rerun fresh seeds too")
    ap.add_argument("--guard-only", action="store_true", help="run: only the guard seeds of each family")
    ap.add_argument("--families", default=os.path.join(ROOT, "results/families.yaml"))
    ap.add_argument("--data", default=os.path.join(ROOT, "results/data"))
    ap.add_argument("--check", action="store_true", help="render: exit 1 if the docs would change")
    a = ap.parse_args()
    if a.jobs < 1:
        fail("--jobs must be >= 1")
    if a.shard:
        m = re.fullmatch(r"(\d+)/(\d+)", a.shard)
        if not m or not 1 <= int(m.group(1)) <= int(m.group(2)):
            fail(f"--shard '{a.shard}': expected i/n with 1 <= i <= n")
        a.shard = (int(m.group(1)), int(m.group(2)))
    families, tolerances, readme = load_families(a.families)
    if a.command == "run":
        return cmd_run(a, families)
    if a.command == "status":
        return cmd_status(a, families)
    if a.command == "guard":
        return cmd_guard(a, families, tolerances)
    import results_render  # the docs side: scripts/results_render.py
    return results_render.render(families, a.data, check=a.check, readme_spec=readme)


if __name__ == "__main__":
    sys.exit(main())
