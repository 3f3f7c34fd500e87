#!/usr/bin/env python3
"""Measures what including orient's public headers costs the compiler, beside GLM.

Each case is one translation unit compiled with

    <compiler> -std=c++17 <opt> -I include -c -o /dev/null <file>

for every compiler and optimization level, --repeat times, strictly one compile at a
time (nothing runs in parallel, so the measurements do not contend). For each case it
reports the median CPU time of the compiler (user + sys of the child and everything it
waited for, from os.wait4) and the median peak resident memory (ru_maxrss, MiB).

Cases:
  empty TU                  the compiler's fixed cost (included in every other row)
  orient/<name>.hpp         each public header alone (orient/glm.hpp only when GLM is
                            installed, since it includes GLM)
  orient/orient.hpp         the umbrella header
  typical orient            bench/compile_time/typical_orient.cpp
  GLM reference             <glm/glm.hpp> + <glm/gtc/quaternion.hpp>
  typical GLM               bench/compile_time/typical_glm.cpp (the same work as
                            typical_orient.cpp, written with GLM)

"x GLM" is a row's CPU time divided by the GLM reference row's (same compiler and
level). A case that does not compile is reported as an error and the run goes on.

Run from anywhere (the repository is found from this script's path):

    python3 bench/compile_time.py
    python3 bench/compile_time.py --compilers g++ --opts -O2 --repeat 9 --json ct.json
    python3 bench/compile_time.py --check   # exit 1 if a header is slower than GLM

--check fails when any of quat, vec, mat3, mat4, convert, interpolate, euler, angle or
rot2 .hpp takes more than 1.0x the GLM reference time, or orient.hpp more than 1.3x, for
any compiler and level (or when one of them, or the reference, does not compile).
GLM comes from Debian's libglm-dev (/usr/include/glm).
"""

import argparse
import datetime
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_bench import cpu_model  # noqa: E402  (the same CPU line as the speed tables)

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCLUDE = os.path.join(REPO, "include")
TYPICAL_DIR = os.path.join(REPO, "bench", "compile_time")
GLM_DIR = "/usr/include/glm"
GLM_REF = "GLM reference"

# --check limits, as a multiple of the GLM reference time.
CHECK_LIMITS = {f"orient/{h}.hpp": 1.0 for h in (
    "quat", "vec", "mat3", "mat4", "convert", "interpolate", "euler", "angle", "rot2")}
CHECK_LIMITS["orient/orient.hpp"] = 1.3


def compiler_version(cc):
    try:
        out = subprocess.run([cc, "--version"], capture_output=True, text=True, check=True).stdout
        return out.splitlines()[0].strip()
    except (OSError, subprocess.CalledProcessError, IndexError):
        return None


def make_cases(tmp):
    """(name, path of the .cpp) for every case, in table order."""
    def tu(name, text):
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    have_glm = os.path.isdir(GLM_DIR)
    cases = [("empty TU", tu("empty.cpp", ""))]
    headers = sorted(h for h in os.listdir(os.path.join(INCLUDE, "orient")) if h.endswith(".hpp"))
    for h in headers:
        if h == "orient.hpp" or (h == "glm.hpp" and not have_glm):
            continue
        cases.append((f"orient/{h}", tu(f"h_{h[:-4]}.cpp", f"#include <orient/{h}>\n")))
    if "orient.hpp" in headers:
        cases.append(("orient/orient.hpp", tu("h_orient.cpp", "#include <orient/orient.hpp>\n")))
    cases.append(("typical orient", os.path.join(TYPICAL_DIR, "typical_orient.cpp")))
    cases.append((GLM_REF, tu("glm_ref.cpp",
                              "#include <glm/glm.hpp>\n#include <glm/gtc/quaternion.hpp>\n")))
    cases.append(("typical GLM", os.path.join(TYPICAL_DIR, "typical_glm.cpp")))
    return cases, have_glm


def compile_once(cmd):
    """Runs one compile; returns (cpu seconds, peak RSS MiB, None) or (.., .., error text)."""
    with tempfile.TemporaryFile() as log:
        try:
            p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT)
        except OSError as e:
            return None, None, str(e)
        # wait4 gives this child's own resource usage (it includes cc1plus etc., which the
        # driver waits for); ru_maxrss is in KiB on Linux.
        _, status, ru = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        cpu = ru.ru_utime + ru.ru_stime
        rss = ru.ru_maxrss / 1024.0
        if p.returncode != 0:
            log.seek(0)
            lines = log.read().decode(errors="replace").splitlines()
            first = next((l for l in lines if "error" in l), lines[0] if lines else "")
            return cpu, rss, f"exit {p.returncode}: {first.strip()}"
        return cpu, rss, None


def measure(compilers, opts, std, repeat, cases):
    """results[(cc, opt)][case] = {cpu_s, rss_mib, samples..., error}."""
    results = {}
    for cc in compilers:
        for opt in opts:
            key = (cc, opt)
            res = {name: {"cpu_samples": [], "rss_samples": [], "error": None} for name, _ in cases}
            # Untimed warm-up: loads the compiler and the headers into the page cache.
            for name, path in cases:
                if name in ("orient/orient.hpp", "typical GLM"):
                    compile_once([cc, f"-std={std}", opt, "-I", INCLUDE, "-c", "-o", os.devnull,
                                  path])
            # Repetitions interleave the cases, so a slow spell of the machine is shared.
            for _ in range(repeat):
                for name, path in cases:
                    r = res[name]
                    if r["error"]:
                        continue
                    cmd = [cc, f"-std={std}", opt, "-I", INCLUDE, "-c", "-o", os.devnull, path]
                    cpu, rss, err = compile_once(cmd)
                    if err:
                        r["error"] = err
                        print(f"error: {cc} {opt} {name}: {err}", file=sys.stderr)
                        continue
                    r["cpu_samples"].append(cpu)
                    r["rss_samples"].append(rss)
            for r in res.values():
                if not r["error"] and r["cpu_samples"]:
                    r["cpu_s"] = statistics.median(r["cpu_samples"])
                    r["rss_mib"] = statistics.median(r["rss_samples"])
            ref = res[GLM_REF]
            for r in res.values():
                if "cpu_s" in r and "cpu_s" in ref and ref["cpu_s"] > 0:
                    r["x_glm"] = r["cpu_s"] / ref["cpu_s"]
            results[key] = res
            print(f"done: {cc} {opt}", file=sys.stderr)
    return results


def print_table(results, cases, meta):
    keys = list(results)
    print(f"# orient compile time vs GLM ({meta['date']})\n")
    versions = "; ".join(f"{cc}: {v}" for cc, v in meta["compilers"].items())
    print(f"Compilers: {versions}. CPU: {meta['cpu']}. Flags: -std={meta['std']} -I include "
          f"-c -o /dev/null. Median of {meta['repeat']} runs, one compile at a time; "
          "CPU s = user+sys, MiB = peak RSS.\n")
    head = ["case"]
    for cc, opt in keys:
        head += [f"{cc} {opt} CPU s", f"{cc} {opt} x GLM", f"{cc} {opt} MiB"]
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join(["---"] + ["---:"] * (len(head) - 1)) + "|")
    for name, _ in cases:
        row = [name]
        for key in keys:
            r = results[key][name]
            if r["error"]:
                row += ["error", "", ""]
            elif "cpu_s" not in r:
                row += ["-", "", ""]
            else:
                x = f"{r['x_glm']:.2f}" if "x_glm" in r else "-"
                row += [f"{r['cpu_s']:.3f}", x, f"{r['rss_mib']:.0f}"]
        print("| " + " | ".join(row) + " |")
    errors = [(k, n, results[k][n]["error"]) for k in keys for n, _ in cases
              if results[k][n]["error"]]
    if errors:
        print("\nErrors:")
        for (cc, opt), name, err in errors:
            print(f"- {cc} {opt} {name}: {err}")


def check(results):
    """The --check failures, as lines of text."""
    failures = []
    for (cc, opt), res in results.items():
        ref = res.get(GLM_REF, {})
        if "cpu_s" not in ref:
            failures.append(f"{cc} {opt}: the GLM reference did not compile: {ref.get('error')}")
            continue
        for name, limit in CHECK_LIMITS.items():
            r = res.get(name)
            if r is None:
                failures.append(f"{cc} {opt} {name}: header not found")
            elif r["error"] or "x_glm" not in r:
                failures.append(f"{cc} {opt} {name}: does not compile: {r['error']}")
            elif r["x_glm"] > limit:
                failures.append(f"{cc} {opt} {name}: {r['x_glm']:.2f}x GLM > {limit:.1f}x "
                                f"({r['cpu_s']:.3f} s vs {ref['cpu_s']:.3f} s)")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--compilers", default="g++,clang++", help="comma-separated (default g++,clang++)")
    ap.add_argument("--opts", default="-O0,-O2", help="comma-separated (default -O0,-O2)")
    ap.add_argument("--repeat", type=int, default=5, help="compiles per case (default 5)")
    ap.add_argument("--std", default="c++17", help="language standard (default c++17)")
    ap.add_argument("--json", metavar="FILE", help="also write the raw numbers here")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 if a checked header exceeds its limit against GLM")
    # "--opts -O0,-O2" would read -O0,-O2 as an option: glue the value to the flag.
    argv, i = [], 0
    raw = sys.argv[1:]
    while i < len(raw):
        if raw[i] == "--opts" and i + 1 < len(raw):
            argv.append("--opts=" + raw[i + 1])
            i += 2
        else:
            argv.append(raw[i])
            i += 1
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat must be at least 1")

    compilers, versions = [], {}
    for cc in (c.strip() for c in args.compilers.split(",") if c.strip()):
        v = compiler_version(cc) if shutil.which(cc) else None
        if v is None:
            print(f"warning: compiler {cc} not found, skipped", file=sys.stderr)
            continue
        compilers.append(cc)
        versions[cc] = v
    if not compilers:
        sys.exit("no compiler found")
    opts = [o.strip() for o in args.opts.split(",") if o.strip()]

    with tempfile.TemporaryDirectory(prefix="orient_ct_") as tmp:
        cases, have_glm = make_cases(tmp)
        if not have_glm:
            print(f"warning: {GLM_DIR} not found (apt-get install libglm-dev): "
                  "the GLM rows will fail", file=sys.stderr)
        meta = {"date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), "cpu": cpu_model(),
                "compilers": versions, "std": args.std, "repeat": args.repeat,
                "host": platform.node()}
        results = measure(compilers, opts, args.std, args.repeat, cases)

    print_table(results, cases, meta)

    if args.json:
        doc = {"meta": meta, "results": [
            dict(compiler=cc, opt=opt, case=name, **results[(cc, opt)][name])
            for cc, opt in results for name, _ in cases]}
        with open(args.json, "w") as f:
            json.dump(doc, f, indent=1)

    if args.check:
        failures = check(results)
        if failures:
            print("\n--check failed:")
            for line in failures:
                print(f"- {line}")
            sys.exit(1)
        print("\n--check passed.")


if __name__ == "__main__":
    main()
