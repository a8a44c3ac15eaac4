#!/usr/bin/python3
"""Re-measures issues 12 and 27 by running the camstick binary on every bad input, fault,
interruption and data-loss case of the issues (and issue 27's recordings as real drivers
and tools write them), and writes results/reliability.md:

    tools/reliability.py [--camstick build/cli/camstick] [--out results/reliability.md]

Every case is run as a user would (an argument vector, no shell); the table gives its
exit code, the first message line and, for fusion, the valid/invalid image counts and
the largest error of a valid image in units of its own sigma (per axis, body frame,
first order). Takes about a minute (short simulated datasets)."""
import argparse
import json
import math
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(camstick, args, env=None, preexec=None, timeout=600):
    p = subprocess.run([camstick] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       env=env, preexec_fn=preexec, timeout=timeout)
    return p.returncode, p.stdout


def message_line(output):
    lines = [l for l in output.splitlines() if l.startswith("camstick:")]
    return lines[0] if lines else (output.splitlines()[-1] if output.strip() else "")


def short_scenario(tmp, seconds):
    text = open(os.path.join(ROOT, "scenarios/paper_square.yaml")).read()
    text = re.sub(r"count: 5", "count: 1", text, count=1)
    text = re.sub(r"durations_s: \[[^\]]*\]", "durations_s: [%g]" % seconds, text, count=1)
    path = os.path.join(tmp, "square_%gs.yaml" % seconds)
    open(path, "w").write(text)
    return path


def read_tum(path):
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(x) for x in line.split()])
    return np.array(rows)


def write_tum(path, rows):
    with open(path, "w") as f:
        for r in rows:
            f.write(" ".join("%.17g" % x for x in r) + "\n")


def quat_to_matrix(q):  # x y z w
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def rotation_log(R):
    c = max(-1.0, min(1.0, (np.trace(R) - 1) / 2))
    a = math.acos(c)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return v * (0.5 if a < 1e-9 else a / (2 * math.sin(a)))


def score(dataset, csv_path):
    """valid, invalid, worst |error|/sigma over valid images and axes, max error (mm)."""
    truth = read_tum(os.path.join(dataset, "truth/camera_at_images.tum"))
    valid = invalid = 0
    worst_sigma = 0.0
    worst_mm = 0.0
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
        for k, line in enumerate(f):
            cols = line.strip().split(",")
            if cols[header.index("valid")] != "1":
                invalid += 1
                continue
            valid += 1
            t = np.array([float(x) for x in cols[2:5]])
            R = quat_to_matrix(np.array([float(x) for x in cols[5:9]]))
            P = np.array([float(x) for x in cols[9:45]]).reshape(6, 6)
            tt = truth[k, 1:4]
            Rt = quat_to_matrix(truth[k, 4:8])
            xi = np.concatenate([R.T @ (tt - t), rotation_log(R.T @ Rt)])
            worst_sigma = max(worst_sigma, float(np.max(np.abs(xi) / np.sqrt(np.diag(P)))))
            worst_mm = max(worst_mm, 1e3 * float(np.linalg.norm(tt - t)))
    return valid, invalid, worst_sigma, worst_mm


def wait_for_handler(pid, limit_s=60.0):
    """Until camstick caught SIGINT (SigCgt bit 2 of /proc/PID/status): a signal before
    main() installs the handler kills at once (nothing written yet), which says nothing."""
    end = time.time() + limit_s
    while time.time() < end:
        try:
            for line in open("/proc/%d/status" % pid):
                if line.startswith("SigCgt:") and int(line.split()[1], 16) & (1 << (signal.SIGINT - 1)):
                    return
        except OSError:
            return
        time.sleep(0.01)


def temporaries(root):
    return [os.path.join(d, n) for d, dirs, files in os.walk(root) for n in dirs + files if ".tmp." in n]


class Report:
    def __init__(self):
        self.rows = []

    def add(self, group, case, outcome, expected_ok, detail=""):
        self.rows.append((group, case, outcome, "holds" if expected_ok else "**FAILS**", detail))
        print("%-12s %-60s %s" % (group, case, "ok" if expected_ok else "FAILS"), file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--camstick", default=os.path.join(ROOT, "build/cli/camstick"))
    parser.add_argument("--out", default=os.path.join(ROOT, "results/reliability.md"))
    a = parser.parse_args()
    cam = os.path.abspath(a.camstick)
    rep = Report()
    tmp = tempfile.mkdtemp(prefix="camstick_reliability_")
    started = time.time()
    try:
        cases(cam, tmp, rep)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"], stdout=subprocess.PIPE,
                            text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                           stdout=subprocess.PIPE, text=True).stdout.strip()
    version = run(cam, ["--version"])[1].strip()
    held = sum(1 for r in rep.rows if r[3] == "holds")
    lines = ["# camstick reliability report (issues 12 and 27, re-measured)", "",
             "Generated by `tools/reliability.py` at commit `%s%s` (%s) in %.0f s. Each row is one bad input, "
             "fault, interruption or data-loss case run through the `camstick` binary as a user would; "
             "\"outcome\" is what this run measured, \"verdict\" whether it meets issues 12 and 27 (exit 2 "
             "naming the place, or an invalid/refused output; never a valid pose more than 5 sigma from the "
             "truth; never an input or a file camstick did not write replaced; SIGINT: exit 130, the old or the "
             "new output set, no temporary file). %d of %d hold." % (commit, "-dirty" if dirty else "", version,
                                                                     time.time() - started, held, len(rep.rows)),
             "", "| class | case | outcome (exit code, message line, counts) | verdict | detail |",
             "|---|---|---|---|---|"]
    for r in rep.rows:
        lines.append("| " + " | ".join(c.replace("|", "\\|").replace("\n", " ") for c in r) + " |")
    lines += ["", "Sigma: the largest |error| / sqrt(covariance diagonal) over the valid images and the six "
              "body-frame axes (first-order log of T_est^-1 T_true). Fuzzing: `tools/fuzz/run.sh SECONDS` "
              "(see tests/fuzz/README.md for its findings).", ""]
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(a.out + ".tmp", a.out)
    print("wrote %s (%d of %d hold)" % (a.out, held, len(rep.rows)))


def fuse_case(cam, rep, group, name, dataset, calib, extra, out):
    code, output = run(cam, ["fuse", dataset, "--calib", calib, "--out", out] + extra)
    if code != 0:
        ok = code == 2 and ": " in message_line(output)
        rep.add(group, name, "exit %d: `%s`" % (code, message_line(output)), ok)
        return
    valid, invalid, sigma, mm = score(dataset, os.path.join(out, "groundtruth_per_image.csv"))
    ok = sigma <= 5.0
    rep.add(group, name, "exit 0; images valid %d, invalid %d; worst valid %.1f sigma (%.1f mm)" %
            (valid, invalid, sigma, mm), ok)


def snapshot(root):
    """Every file below root with its bytes (what a refusal must leave as it was)."""
    files = {}
    for d, _, names in os.walk(root):
        for n in names:
            p = os.path.join(d, n)
            if os.path.isfile(p) and not os.path.islink(p):
                files[os.path.relpath(p, root)] = open(p, "rb").read()
    return files


def data_loss_cases(cam, tmp, rep, scen16):
    """Issue 27, 1: every case that once replaced a user's files with exit 0."""
    top = os.path.join(tmp, "loss")
    os.makedirs(top)
    ds = os.path.join(top, "ds")
    run(cam, ["simulate", scen16, "--out", ds])
    calib = os.path.join(ds, "truth/handeye.yaml")
    copy = os.path.join(top, "R")
    shutil.copytree(os.path.join(ROOT, "results"), copy)
    os.symlink(ds, os.path.join(top, "link"))
    sweep = os.path.join(top, "s.yaml")
    open(sweep, "w").write("name: quick\nscenario: %s\nset: {datasets.count: 1, datasets.durations_s: [2]}\n"
                           "seed: 5\nseeds: 1\npipeline: {vision: oracle, fuse: true, filter: eskf}\n"
                           "axes:\n  - {key: rates.tracking_hz, values: [100]}\nmetrics: [fusion_mm]\n"
                           % os.path.join(ROOT, "scenarios/paper_square.yaml"))
    p_dir = os.path.join(top, "P")
    run(cam, ["sweep", sweep, "--no-plots", "--quiet", "--out", p_dir])
    open(os.path.join(p_dir, "thesis.tex"), "w").write("\\chapter{Results}\n")
    os.makedirs(os.path.join(top, "existing_dir"))
    open(os.path.join(top, "afile"), "w").write("a file")

    def case(name, args, cwd=None):
        before = snapshot(top)
        p = subprocess.run([cam] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=cwd)
        after = snapshot(top)
        changed = sorted(set(before) ^ set(after) | {k for k in before if k in after and before[k] != after[k]})
        rep.add("data loss", name, "exit %d: `%s`; files changed or gone: %d" %
                (p.returncode, message_line(p.stdout), len(changed)), p.returncode == 2 and not changed,
                ", ".join(changed[:3]))
    case("`fuse DS --calib C --out DS`", ["fuse", ds, "--calib", calib, "--out", ds])
    case("`cd DS; fuse . --calib truth/handeye.yaml --out .`", ["fuse", ".", "--calib", "truth/handeye.yaml",
                                                                "--out", "."], cwd=ds)
    case("`fuse DS --out LINK` (a symbolic link to DS)", ["fuse", ds, "--calib", calib, "--out",
                                                          os.path.join(top, "link")])
    case("`fuse DS --out DS/tracking` (inside the input)", ["fuse", ds, "--calib", calib, "--out",
                                                             os.path.join(ds, "tracking")])
    case("`fuse DS --out DS/..` (holds the input)", ["fuse", ds, "--calib", calib, "--out", os.path.join(ds, "..")])
    case("`export DS --euroc DS`", ["export", ds, "--euroc", ds])
    case("`simulate S --out R`, R a copy of results/", ["simulate", scen16, "--out", copy])
    case("`fuse DS --calib C --out R`, R a copy of results/", ["fuse", ds, "--calib", calib, "--out", copy])
    case("`sweep SWEEP --out P` with P/thesis.tex", ["sweep", sweep, "--no-plots", "--quiet", "--out", p_dir])
    case("`calibrate DS --out EXISTING_DIR`", ["calibrate", ds, "--out", os.path.join(top, "existing_dir")])
    case("`export DS --tum DIR`", ["export", ds, "--tum", os.path.join(top, "existing_dir")])
    case("`fuse DS --out afile/sub`", ["fuse", ds, "--calib", calib, "--out", os.path.join(top, "afile/sub")])
    # SIGINT at any moment of a single-dataset simulate: the earlier set whole, or the new one.
    out = os.path.join(top, "sim")
    old = ["simulate", os.path.join(ROOT, "scenarios/paper_square.yaml"), "--dataset", "1", "--out", out]
    run(cam, old)
    counts = {"130": 0, "0": 0, "other": 0}
    bad = 0
    for delay in [0.0, 0.05, 0.2, 0.5, 1.0, 1.5]:
        before = snapshot(out)
        p = subprocess.Popen([cam] + old + ["--seed", "99"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True)
        wait_for_handler(p.pid)
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        p.communicate()
        counts[str(p.returncode) if p.returncode in (0, 130) else "other"] += 1
        if p.returncode == 130 and snapshot(out) != before:
            bad += 1
        bad += len(temporaries(top))
        if p.returncode == 0:
            run(cam, old)
    rep.add("data loss", "SIGINT to a single-dataset `simulate` 0-1.5 s after its handler is installed",
            "exit 130: %d, exit 0: %d, other: %d; an earlier set changed by exit 130, or temporaries: %d" %
            (counts["130"], counts["0"], counts["other"], bad), bad == 0 and counts["other"] == 0 and counts["130"] > 0)


def cases(cam, tmp, rep):
    scen16 = short_scenario(tmp, 16)
    base = os.path.join(tmp, "base")
    code, out = run(cam, ["simulate", scen16, "--out", base])
    assert code == 0, out
    calib = os.path.join(base, "truth/handeye.yaml")

    # --- no shell
    marker = os.path.join(tmp, "PWNED")
    hostile = os.path.join(tmp, "it's; touch PWNED; $(touch %s) 'x y" % marker)
    code, output = run(cam, ["reproduce", "--out", hostile, "--only", "E1", "--max-duration", "3",
                             "--max-datasets", "1", "--quiet"])
    rep.add("no shell", "reproduce --out \"it's; touch PWNED; $(touch …) 'x y\" --only E1",
            "exit %d; figure %s; PWNED %s" % (code, "drawn" if os.path.exists(os.path.join(hostile, "e1_tracking_dataset1.png")) else "missing",
                                             "created" if os.path.exists(marker) or os.path.exists("PWNED") else "absent"),
            code == 0 and not os.path.exists(marker))

    # --- interruptions
    fused = os.path.join(tmp, "fused")
    old = ["fuse", base, "--calib", calib, "--out", fused]
    run(cam, old)
    results = {"130": 0, "0": 0, "other": 0}
    bad = 0
    for delay in [0.05, 0.2, 0.4, 0.7, 1.0]:
        p = subprocess.Popen([cam] + old + ["--smooth"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        wait_for_handler(p.pid)
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        output = p.communicate()[0]
        key = str(p.returncode) if p.returncode in (0, 130) else "other"
        results[key] += 1
        manifest = json.load(open(os.path.join(fused, "manifest.json")))
        for f in manifest["outputs"]:
            if not os.path.exists(os.path.join(fused, f["path"])):
                bad += 1
        bad += len(temporaries(tmp))
        if p.returncode == 0:
            run(cam, old)
    rep.add("interruption", "SIGINT to `fuse --smooth` 50, 200, 400, 700, 1000 ms after its handler is installed",
            "exit 130: %d, exit 0: %d, other: %d; incomplete sets or temporaries: %d" %
            (results["130"], results["0"], results["other"], bad), bad == 0 and results["other"] == 0)
    res = os.path.join(tmp, "results")
    counts = {"130": 0, "0": 0, "other": 0}
    bad = 0
    for delay in [0.3, 1.0, 2.0]:
        p = subprocess.Popen([cam, "reproduce", "--out", res, "--only", "E1", "--max-duration", "20",
                              "--max-datasets", "1", "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        wait_for_handler(p.pid)
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        output = p.communicate()[0]
        counts[str(p.returncode) if p.returncode in (0, 130) else "other"] += 1
        bad += len(temporaries(tmp)) + (1 if "Traceback" in output else 0)
    rep.add("interruption", "SIGINT to `reproduce --only E1 --max-duration 20` 0.3, 1, 2 s after its handler is installed",
            "exit 130: %d, exit 0: %d, other: %d; temporaries or Python tracebacks: %d" %
            (counts["130"], counts["0"], counts["other"], bad), bad == 0 and counts["other"] == 0)

    # --- full disk (RLIMIT_FSIZE: every write beyond 64 kB fails as on a full disk)
    def small_disk():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (65536, 65536))
    full = os.path.join(tmp, "full")
    code, output = run(cam, ["fuse", base, "--calib", calib, "--out", full], preexec=small_disk)
    rep.add("fault", "fuse with writes failing after 64 kB (full disk)",
            "exit %d: `%s`; temporaries left: %d; output set present: %s" %
            (code, message_line(output), len(temporaries(tmp)), os.path.exists(full)),
            code == 1 and not temporaries(tmp) and not os.path.exists(full))

    # --- stale outputs
    reused = os.path.join(tmp, "reused")
    run(cam, ["simulate", scen16, "--out", reused])
    run(cam, ["fuse", reused, "--calib", os.path.join(reused, "truth/handeye.yaml")])
    code, output = run(cam, ["simulate", scen16, "--out", reused, "--seed", "7"])
    stale = [p for p in ("fused",) if os.path.exists(os.path.join(reused, p))]
    rep.add("mixed outputs", "simulate into its reused --out with the dataset's own fused/",
            "exit %d; stale left: %s" % (code, ", ".join(stale) or "none"), code == 0 and not stale)
    mine = os.path.join(tmp, "mine")
    os.makedirs(mine)
    open(os.path.join(mine, "notes.txt"), "w").write("mine")
    code, output = run(cam, ["simulate", scen16, "--out", mine])
    rep.add("mixed outputs", "simulate --out a non-empty directory that is not an output set",
            "exit %d: `%s`" % (code, message_line(output)), code == 2 and os.path.exists(os.path.join(mine, "notes.txt")))
    data_loss_cases(cam, tmp, rep, scen16)

    # --- valid but wrong
    ident = os.path.join(tmp, "identity.yaml")
    open(ident, "w").write("T_H1_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\nT_H2_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\n")
    fuse_case(cam, rep, "valid but wrong", "identity T_H1_C and T_H2_C", base, ident, [], os.path.join(tmp, "o1"))
    text = open(calib).read()
    huge = os.path.join(tmp, "huge.yaml")
    open(huge, "w").write(re.sub(r"t: \[[^,\]]*", "t: [1e300", text, count=1))
    fuse_case(cam, rep, "valid but wrong", "calibration translation 1e300", base, huge, [], os.path.join(tmp, "o2"))

    def variant(name, edit):
        d = os.path.join(tmp, name)
        shutil.copytree(base, d)
        shutil.rmtree(os.path.join(d, "fused"), ignore_errors=True)
        edit(d)
        return d

    def gap_and_jump(d):
        c1 = read_tum(os.path.join(d, "tracking/controller_1.tum"))
        c2 = read_tum(os.path.join(d, "tracking/controller_2.tum"))
        c2 = c2[(c2[:, 0] < 3.0) | (c2[:, 0] >= 13.0)]
        jump = (c1[:, 0] >= 8.0) & (c1[:, 0] < 13.0)
        c1[jump, 3] += 0.05
        write_tum(os.path.join(d, "tracking/controller_1.tum"), c1)
        write_tum(os.path.join(d, "tracking/controller_2.tum"), c2)
    gap = variant("gap", gap_and_jump)
    for f in ["eskf", "paper-ukf", "average"]:
        fuse_case(cam, rep, "valid but wrong", "controller 2 missing 3-13 s, 5 cm jump of controller 1 at 8-13 s, %s" % f,
                  gap, calib, ["--filter", f], os.path.join(tmp, "o_gap_" + f))
    fuse_case(cam, rep, "valid but wrong", "the same, smoother (--smooth)", gap, calib, ["--smooth"],
              os.path.join(tmp, "o_gap_smooth"))

    def small_jump_in_gap(d):
        c1 = read_tum(os.path.join(d, "tracking/controller_1.tum"))
        c2 = read_tum(os.path.join(d, "tracking/controller_2.tum"))
        c2 = c2[(c2[:, 0] < 3.0) | (c2[:, 0] >= 13.0)]
        c1[(c1[:, 0] >= 8.0) & (c1[:, 0] < 10.0), 3] += 0.01
        write_tum(os.path.join(d, "tracking/controller_1.tum"), c1)
        write_tum(os.path.join(d, "tracking/controller_2.tum"), c2)
    small = variant("gap_small", small_jump_in_gap)
    for f in ["eskf", "paper-ukf", "average", "controller1"]:
        fuse_case(cam, rep, "valid but wrong", "controller 2 missing 3-13 s, 1 cm jump of controller 1 at 8-10 s, %s" % f,
                  small, calib, ["--filter", f], os.path.join(tmp, "o_small_" + f))

    def ramp_in_gap(d):
        c1 = read_tum(os.path.join(d, "tracking/controller_1.tum"))
        c2 = read_tum(os.path.join(d, "tracking/controller_2.tum"))
        c2 = c2[(c2[:, 0] < 3.0) | (c2[:, 0] >= 13.0)]
        # 10 cm/s for 0.5 s, then held: a drift much slower than the stick's own motion
        # cannot be told from motion while one controller is seen (docs/valid_pose.md).
        ramp = (c1[:, 0] >= 8.0) & (c1[:, 0] < 8.5)
        held = (c1[:, 0] >= 8.5) & (c1[:, 0] < 13.0)
        c1[ramp, 3] += 0.05 * (c1[ramp, 0] - 8.0) / 0.5
        c1[held, 3] += 0.05
        write_tum(os.path.join(d, "tracking/controller_1.tum"), c1)
        write_tum(os.path.join(d, "tracking/controller_2.tum"), c2)
    ramped = variant("gap_ramp", ramp_in_gap)
    for f in ["eskf", "paper-ukf", "average"]:
        fuse_case(cam, rep, "valid but wrong", "controller 2 missing 3-13 s, controller 1 ramping 5 cm over 8-8.5 s, then held, %s" % f,
                  ramped, calib, ["--filter", f], os.path.join(tmp, "o_ramp_" + f))

    def jump_both(d):
        c1 = read_tum(os.path.join(d, "tracking/controller_1.tum"))
        c1[(c1[:, 0] >= 3.0) & (c1[:, 0] < 5.0), 3] += 0.03
        write_tum(os.path.join(d, "tracking/controller_1.tum"), c1)
    both = variant("jump3", jump_both)
    for f in ["average", "paper-ukf", "eskf"]:
        fuse_case(cam, rep, "valid but wrong", "3 cm jump of controller 1 for 2 s, both present, %s" % f, both, calib,
                  ["--filter", f], os.path.join(tmp, "o_jump3_" + f))
    for f in ["controller1", "controller2"]:
        fuse_case(cam, rep, "baselines", "fuse --filter %s (the other controller unused by design)" % f, base, calib,
                  ["--filter", f], os.path.join(tmp, "o_base_" + f))

    def big_jump(d):
        c1 = read_tum(os.path.join(d, "tracking/controller_1.tum"))
        jump = (c1[:, 0] >= 3.0) & (c1[:, 0] < 5.0)
        c1[jump, 1] += 0.5
        write_tum(os.path.join(d, "tracking/controller_1.tum"), c1)
    jumped = variant("jump50", big_jump)
    for f in ["paper-ukf", "average", "eskf"]:
        fuse_case(cam, rep, "valid but wrong", "50 cm jump of controller 1 for 2 s, %s" % f, jumped, calib,
                  ["--filter", f], os.path.join(tmp, "o_jump_" + f))

    # --- silently accepted
    empty = variant("empty", lambda d: open(os.path.join(d, "tracking/controller_2.tum"), "w").write("# no samples\n"))
    fuse_case(cam, rep, "silently accepted", "empty controller_2.tum", empty, calib, [], os.path.join(tmp, "o3"))

    def shift_images(d):
        p = os.path.join(d, "images/images.csv")
        lines = open(p).read().splitlines()
        out = [lines[0]] + ["%.9f,%s" % (float(l.split(",")[0]) + 1000.0, l.split(",")[1]) for l in lines[1:]]
        open(p, "w").write("\n".join(out) + "\n")
    shifted = variant("clocks", shift_images)
    fuse_case(cam, rep, "silently accepted", "image clock 1000 s after the tracking clock", shifted, calib, [],
              os.path.join(tmp, "o4"))

    # --- YAML and loader cases (issue 12 item 3; the io developer's fixes, re-measured here)
    def yaml_case(name, path, args):
        code, output = run(cam, args)
        rep.add("bad input", name, "exit %d: `%s`" % (code, message_line(output)),
                code == 2 and os.path.basename(path) in message_line(output))
    scen_text = open(scen16).read()
    for name, text in [("scenario key that is a list `[a, b]: 3`", scen_text + "[a, b]: 3\n"),
                       ("scenario with a duplicate key (seed twice)", scen_text + "seed: 5\n"),
                       ("scenario with an unknown key", scen_text + "sead: 5\n")]:
        p = os.path.join(tmp, "bad_%d.yaml" % len(rep.rows))
        open(p, "w").write(text)
        yaml_case(name, p, ["simulate", p, "--out", os.path.join(tmp, "never")])
    for name, text in [("calibration with an unknown key", open(calib).read() + "T_H3_C: 1\n"),
                       ("calibration with a duplicate key", open(calib).read() + open(calib).read().splitlines()[0] + "\n"),
                       ("calibration with a non-scalar value", "T_H1_C: {t: [[0], 0, 0], q_xyzw: [0, 0, 0, 1]}\n"
                        "T_H2_C: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}\n")]:
        p = os.path.join(tmp, "calib_%d.yaml" % len(rep.rows))
        open(p, "w").write(text)
        yaml_case(name, p, ["fuse", base, "--calib", p, "--out", os.path.join(tmp, "never")])
    fusion_file = os.path.join(tmp, "fusion_list.yaml")
    open(fusion_file, "w").write("fusion:\n  timeout_s: [1, 2]\n")
    yaml_case("--fusion file with a non-scalar value", fusion_file,
              ["fuse", base, "--calib", calib, "--fusion", fusion_file, "--out", os.path.join(tmp, "never")])

    def embed_bad(d):
        # A first line "[a, b]: 3" inside the embedded scenario (a literal block).
        p = os.path.join(d, "dataset.yaml")
        lines = open(p).read().splitlines()
        for i, line in enumerate(lines):
            if line.startswith("scenario:") and i + 1 < len(lines):
                indent = lines[i + 1][:len(lines[i + 1]) - len(lines[i + 1].lstrip())]
                lines.insert(i + 1, indent + "[a, b]: 3")
                break
        open(p, "w").write("\n".join(lines) + "\n")
    embedded = variant("embedded", embed_bad)
    yaml_case("malformed scenario embedded in dataset.yaml", os.path.join(embedded, "dataset.yaml"),
              ["fuse", embedded, "--calib", calib, "--out", os.path.join(tmp, "never")])

    # --- recordings (issue 8's readers, fuzzed by tests/fuzz): the fuzzer's damaged bag, a
    # bag cut short, and a malformed libsurvive line, each through `camstick import`.
    finding = os.path.join(ROOT, "tests/fuzz/regressions/rosbag/oom_header_length.bag")
    yaml_case("rosbag whose header length the fuzzer damaged (librosbag allocated 2.3 GB for it)", finding,
              ["import", finding, "--out", os.path.join(tmp, "never_bag")])
    seed = open(os.path.join(ROOT, "tests/fuzz/corpus/rosbag/two_controllers.bag"), "rb").read()
    cut = os.path.join(tmp, "cut.bag")
    open(cut, "wb").write(seed[:len(seed) - 10])
    yaml_case("rosbag cut short", cut, ["import", cut, "--out", os.path.join(tmp, "never_cut")])
    rec = os.path.join(tmp, "bad.rec")
    open(rec, "w").write("0.1 WM0 POSE 0 0 0 1 0 0 0\n0.2 WM1 POSE 0 0 0 1 0 0 0\n0.3 WM0 POSE 0 0 x 1 0 0 0\n")
    code, output = run(cam, ["import", rec, "--out", os.path.join(tmp, "never_rec")])
    rep.add("bad input", "libsurvive .rec with a malformed POSE line", "exit %d: `%s`" % (code, message_line(output)),
            code == 2 and "bad.rec:3" in message_line(output))
    recording_cases(cam, tmp, rep)


def survive_number(x, hexadecimal=False):
    """A number as libsurvive's recorder prints it: "%0.6f " (or "%0.6a " with
    USE_HEX_FLOAT_PRINTF; Python's float.hex, rounded to 6 hex digits, is the same value)."""
    if not hexadecimal:
        return "%0.6f " % x
    m, e = math.frexp(x)  # x = m 2^e, 0.5 <= |m| < 1
    if x == 0:
        return "0x0.000000p+0 "
    mantissa = round(abs(m) * 2 * (1 << 24))  # 1.xxxxxx in 24 fraction bits
    exponent = e - 1
    if mantissa >= (2 << 24):
        mantissa //= 2
        exponent += 1
    return "%s0x1.%06xp%+d " % ("-" if x < 0 else "", mantissa - (1 << 24), exponent)


def wand_recording(seconds, names=("WM0", "WM1"), kind="POSE", hexadecimal=False):
    """Lines of two wands on a stick at 250 Hz, as survive_recording.c writes them."""
    lines = [survive_number(0.0, hexadecimal) + "INFO LOG survive-cli\r\n"]
    end = "\r\n" if kind == "POSE" else "\n"
    for i in range(int(seconds * 250)):
        t = 1.25 + 0.004 * i
        a = 0.3 * math.sin(0.4 * t)
        q = (math.cos(a / 2), math.sin(a / 2), 0.0, 0.0)
        for k, name in enumerate(names):
            p = (0.5 * math.sin(0.7 * t) + 0.2 * k, 0.3 * math.cos(0.5 * t), 1.0 + 0.05 * t)
            lines.append(survive_number(t, hexadecimal) + "%s %s " % (name, kind) +
                         "".join(survive_number(x, hexadecimal) for x in p + q) + end)
        lines.append(survive_number(t, hexadecimal) + names[0] + " VELOCITY " +
                     "".join(survive_number(0.0, hexadecimal) for _ in range(6)) + "\r\n")
    return lines


def tum_rows(path):
    return [l for l in open(path) if l.strip() and not l.startswith("#")]


def recording_cases(cam, tmp, rep):
    """Issue 27 section 2: recordings as real drivers and tools write them."""
    import gzip
    import zlib

    def imported(out):
        return [len(tum_rows(os.path.join(out, "tracking/controller_%d.tum" % k))) for k in (1, 2)]

    # A killed recorder: the last line cut after 5 of its 10 fields, no line end.
    lines = wand_recording(2.0)
    cut_line = lines[-3][:len(" ".join(lines[-3].split(" ")[:5])) + 1]
    killed = os.path.join(tmp, "killed.rec")
    open(killed, "w", newline="").write("".join(lines[:-3]) + cut_line)
    out = os.path.join(tmp, "killed_ds")
    code, output = run(cam, ["import", killed, "--out", out])
    expected = [sum(1 for l in lines[:-3] if " %s POSE " % n in l) for n in ("WM0", "WM1")]
    got = imported(out) if code == 0 else None
    rep.add("recordings", "libsurvive .rec of a killed recorder (last line cut after 5 of 10 fields)",
            "exit %d: `%s`; poses %s of %s" % (code, message_line(output), got, expected),
            code == 0 and "has no line end" in output and got == expected)

    # A .rec.gz cut in the middle of its gzip stream (survive-cli writes through zlib).
    whole = "".join(wand_recording(8.0)).encode()
    packed = gzip.compress(whole)
    cut_gz = os.path.join(tmp, "cut.rec.gz")
    open(cut_gz, "wb").write(packed[:len(packed) // 2])
    prefix = zlib.decompressobj(16 + zlib.MAX_WBITS).decompress(packed[:len(packed) // 2])
    complete = prefix[:prefix.rfind(b"\n") + 1].decode().splitlines(True)
    expected = [sum(1 for l in complete if " %s POSE " % n in l) for n in ("WM0", "WM1")]
    out = os.path.join(tmp, "cut_gz_ds")
    code, output = run(cam, ["import", cut_gz, "--out", out])
    got = imported(out) if code == 0 else None
    rep.add("recordings", "libsurvive .rec.gz whose gzip stream was cut at half its bytes",
            "exit %d: `%s`; poses %s of %s (from Python's zlib)" % (code, message_line(output), got, expected),
            code == 0 and "gzip stream ends early" in output and "%d complete lines" % len(complete) in output
            and got == expected)
    crc = bytearray(packed)
    crc[-8] ^= 0x5A
    bad_crc = os.path.join(tmp, "crc.rec.gz")
    open(bad_crc, "wb").write(bytes(crc))
    code, output = run(cam, ["import", bad_crc, "--out", os.path.join(tmp, "never_crc")])
    rep.add("recordings", "libsurvive .rec.gz with a wrong CRC in its trailer",
            "exit %d: `%s`" % (code, message_line(output)), code == 2 and "crc.rec.gz" in message_line(output))

    rec = os.path.join(tmp, "t20.rec")
    open(rec, "w", newline="").write("".join(wand_recording(0.2, ("T20", "WM1"))))
    code, output = run(cam, ["import", rec, "--out", os.path.join(tmp, "never_t20"), "--objects", "T20,T20"])
    rep.add("recordings", "libsurvive `--objects T20,T20`", "exit %d: `%s`" % (code, message_line(output)),
            code == 2 and "T20 named twice" in message_line(output))

    ext = os.path.join(tmp, "external.rec")
    open(ext, "w", newline="").write("".join(wand_recording(1.0, ("replay_WM0", "replay_WM1"), "EXTERNAL_POSE")))
    out = os.path.join(tmp, "external_ds")
    code, output = run(cam, ["import", ext, "--out", out, "--objects", "replay_WM0,replay_WM1"])
    got = imported(out) if code == 0 else None
    rep.add("recordings", "libsurvive objects with only EXTERNAL_POSE lines", "exit %d; poses %s of [250, 250]" %
            (code, got), code == 0 and got == [250, 250])

    hexrec = os.path.join(tmp, "hex.rec")
    hex_lines = wand_recording(1.0, hexadecimal=True)
    open(hexrec, "w", newline="").write("".join(hex_lines))
    out = os.path.join(tmp, "hex_ds")
    code, output = run(cam, ["import", hexrec, "--out", out])
    worst = float("inf")
    if code == 0:
        c1 = read_tum(os.path.join(out, "tracking/controller_1.tum"))
        written = np.array([[float.fromhex(x) for x in l.split()[3:6]] for l in hex_lines if " WM0 POSE " in l])
        worst = float(np.max(np.abs(c1[:, 1:4] - written)))
    rep.add("recordings", "libsurvive recording in hex floats (USE_HEX_FLOAT_PRINTF, `%0.6a`)",
            "exit %d; named: %s; largest position difference to the written values %.1e m" %
            (code, "hex-float form" in output, worst), code == 0 and "hex-float form" in output and worst < 1e-12)

    # Camera files: OpenVINS' camchain layout ("%YAML:1.0" above Kalibr keys), OpenCV's pinhole.
    base_rec = os.path.join(tmp, "base.rec")
    open(base_rec, "w", newline="").write("".join(wand_recording(0.2)))
    chain = os.path.join(tmp, "kalibr_imucam_chain.yaml")
    open(chain, "w").write("%YAML:1.0\n\ncam0:\n  T_cam_imu:\n    - [1.0, 0.0, 0.0, 0.04]\n    - [0.0, 1.0, 0.0, 0.0]\n"
                           "    - [0.0, 0.0, 1.0, 0.0]\n    - [0.0, 0.0, 0.0, 1.0]\n  cam_overlaps: []\n"
                           "  camera_model: pinhole\n  distortion_coeffs: [0.0035, 0.0007, -0.0021, 0.0002]\n"
                           "  distortion_model: equidistant\n  intrinsics: [190.98, 190.97, 254.93, 256.90]\n"
                           "  resolution: [512, 512]\n  rostopic: /cam0/image_raw\n")
    code, output = run(cam, ["import", base_rec, "--out", os.path.join(tmp, "camchain_ds"), "--camera", chain])
    rep.add("recordings", "Kalibr camchain starting with `%YAML:1.0` (OpenVINS)", "exit %d; format: %s" %
            (code, "kalibr camchain cam0" in output), code == 0 and "kalibr camchain cam0" in output)
    pinhole = os.path.join(tmp, "pinhole.yml")
    open(pinhole, "w").write("%YAML:1.0\n---\nimage_width: 1600\nimage_height: 1200\nfisheye_model: 0\n"
                             "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                             "   data: [ 655.5, 0., 799.1, 0., 655.7, 600.2, 0., 0., 1. ]\n"
                             "distortion_coefficients: !!opencv-matrix\n   rows: 4\n   cols: 1\n   dt: d\n"
                             "   data: [ -0.28, 0.07, 0.0002, 0.00002 ]\n")
    code, output = run(cam, ["import", base_rec, "--out", os.path.join(tmp, "never_pinhole"), "--camera", pinhole])
    rep.add("recordings", "OpenCV FileStorage with `fisheye_model: 0` and 4 coefficients",
            "exit %d: `%s`" % (code, message_line(output)), code == 2 and "fisheye_model" in message_line(output))

    # evaluate on an import that states no rate, without a calibration.
    code, output = run(cam, ["evaluate", os.path.join(tmp, "killed_ds"), "--no-figures"])
    rep.add("recordings", "evaluate a libsurvive import (no rates.tracking_hz) without --calib",
            "exit %d; %s" % (code, "; ".join(l for l in output.splitlines()
                                             if l.startswith(("tracking rate", "rigidity:")))),
            code == 0 and "median interval" in output and "left out" in output)

    # EuRoC: a body-frame ground truth without cam0/sensor.yaml, and a header-only pose sensor.
    euroc = os.path.join(tmp, "euroc", "mav0")
    header = "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n"
    for name, rows in (("controller_1", 100), ("controller_2", 100), ("state_groundtruth_estimate0", 200)):
        os.makedirs(os.path.join(euroc, name))
        with open(os.path.join(euroc, name, "data.csv"), "w") as f:
            f.write(header)
            for i in range(rows):
                f.write("%d,%.9f,0,1,1,0,0,0%s\n" % (1403636579000000000 + i * (10000000 if rows == 100 else 5000000),
                                                     0.01 * i, ",0,0,0,0,0,0,0,0,0" if rows == 200 else ""))
    out = os.path.join(tmp, "euroc_ds")
    code, output = run(cam, ["import", os.path.dirname(euroc), "--out", out])
    body = os.path.exists(os.path.join(out, "truth/body_groundtruth.tum"))
    camera = os.path.exists(os.path.join(out, "truth/camera_at_images.tum"))
    rep.add("recordings", "EuRoC body-frame ground truth without cam0/sensor.yaml",
            "exit %d; body truth kept: %s; stored as camera truth: %s" % (code, body, camera),
            code == 0 and body and not camera)
    code, output = run(cam, ["export", out, "--tum", os.path.join(tmp, "euroc_gt.tum")])
    rep.add("recordings", "export --tum of that import (no camera truth)", "exit %d: `%s`" %
            (code, message_line(output)), code == 2 and "no camera truth" in message_line(output))
    open(os.path.join(euroc, "controller_1", "data.csv"), "w").write(header)
    code, output = run(cam, ["import", os.path.dirname(euroc), "--out", os.path.join(tmp, "never_euroc")])
    rep.add("recordings", "EuRoC `controller_1/data.csv` with only its header",
            "exit %d: `%s`" % (code, message_line(output)),
            code == 2 and "controller_1/data.csv" in message_line(output))

    bag_cases(cam, tmp, rep)


def bag_cases(cam, tmp, rep):
    """Rosbags: 16 bytes of 0xff in the middle, and a tracker below a tf chain."""
    seed = open(os.path.join(ROOT, "tests/fuzz/corpus/rosbag/two_controllers.bag"), "rb").read()
    middle = len(seed) // 2
    damaged = os.path.join(tmp, "ff.bag")
    open(damaged, "wb").write(seed[:middle] + b"\xff" * 16 + seed[middle + 16:])
    out = os.path.join(tmp, "ff_ds")
    code, output = run(cam, ["import", damaged, "--out", out])
    nan = code == 0 and any("nan" in open(os.path.join(out, "tracking/controller_%d.tum" % k)).read() for k in (1, 2))
    rep.add("recordings", "rosbag with 16 bytes of 0xff in the middle", "exit %d: `%s`; NaN written: %s" %
            (code, message_line(output), nan),
            (code == 2 and "ff.bag" in message_line(output)) or (code == 0 and not nan))

    try:
        import rosbag
        import rospy
        from geometry_msgs.msg import TransformStamped
        from tf2_msgs.msg import TFMessage
    except ImportError as e:
        rep.add("recordings", "rosbag with a tf chain", "not run: %s (python3-rosbag)" % e, False)
        return

    def transform(stamp_ns, parent, child, p, q):
        t = TransformStamped()
        t.header.stamp = rospy.Time(stamp_ns // 1000000000, stamp_ns % 1000000000)
        t.header.frame_id, t.child_frame_id = parent, child
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = p
        t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = q
        return t

    def matrix(p, q):
        m = np.eye(4)
        m[:3, :3] = quat_to_matrix(np.array(q))
        m[:3, 3] = p
        return m

    chain = os.path.join(tmp, "chain.bag")
    t0 = 1700000000 * 1000000000
    statics = [("world", "odom", (1.0, 2.0, 0.0), (0.0, 0.0, 0.3826834323650898, 0.9238795325112867)),
               ("base_footprint", "base_link", (0.1, 0.0, 0.3), (0.0, 0.0, 0.0, 1.0))]
    expected = []
    with rosbag.Bag(chain, "w") as bag:
        bag.write("/tf_static", TFMessage([transform(t0, *s) for s in statics]), rospy.Time(t0 // 1000000000))
        for i in range(150):
            ns = t0 + i * 20000000
            yaw = 0.01 * i
            footprint = ((0.02 * i, 0.0, 0.0), (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)))
            hand = ((0.5, 0.1 * math.sin(0.05 * i), 1.2), (0.0, 0.0, 0.0, 1.0))
            msg = TFMessage([transform(ns, "odom", "base_footprint", *footprint),
                             transform(ns, "world", "controller_2", *hand)])
            bag.write("/tf", msg, rospy.Time(ns // 1000000000, ns % 1000000000))
            expected.append(matrix(*statics[0][2:]) @ matrix(*footprint) @ matrix(*statics[1][2:]))
    out = os.path.join(tmp, "chain_ds")
    code, output = run(cam, ["import", chain, "--out", out, "--controller-frames", "base_link,controller_2"])
    worst = float("inf")
    if code == 0:
        rows = read_tum(os.path.join(out, "tracking/controller_1.tum"))
        if len(rows) == len(expected):
            worst = max(float(np.max(np.abs(matrix(r[1:4], r[4:8]) - e))) for r, e in zip(rows, expected))
    rep.add("recordings", "rosbag: tracker base_link below odom -> base_footprint (/tf) and /tf_static",
            "exit %d%s; largest difference to numpy's composition of the chain %.1e" %
            (code, "" if code == 0 else ": `%s`" % message_line(output), worst),
            code == 0 and worst < 1e-9)


if __name__ == "__main__":
    main()
