#!/usr/bin/python3
"""Peer comparison of generation time: det J with SymPy, the way a SymPy user would write it.

For each robot (default: PUMA 560 and UR5, from robots/*.yaml, link lengths as symbols exactly as
kinegen has them): build T_0^i from the standard DH table with sympy.cos/sin, the geometric
Jacobian [z x (p_e - o); z], det(J) (SymPy's default method), then simplify() and factor().
Each robot runs in its own process under a time cap, reporting each step's time as it ends, so
a capped run still says how far it got. kinegen's time for the same det (`kinegen analyze SPEC
--quiet`, which also factors det J and derives the singular conditions) is measured beside it,
and the ratio printed.

    /usr/bin/python3 bench/sympy_peer.py --kinegen build-bench/generator/kinegen --cap 300

SymPy comes from the Debian package python3-sympy; if it is missing, this script installs it
(apt-get, as root) when it runs, and only then.
"""
import argparse
import multiprocessing as mp
import os
import random
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def ensure_sympy():
    try:
        import sympy  # noqa: F401
        return
    except ImportError:
        pass
    if os.geteuid() != 0:
        sys.exit("sympy_peer: python3-sympy is missing; install it with: sudo apt-get install python3-sympy")
    print("sympy_peer: installing python3-sympy (Debian package)", file=sys.stderr)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", "python3-sympy"], check=True, env=env)


def load_spec(path):
    import yaml
    with open(path) as f:
        return yaml.safe_load(f)


def sympy_det(spec, queue, cpu_cap):
    """Child process: sends (step, seconds) as each step ends, then ('done', summary). The kernel
    ends it (SIGXCPU) once it has used cpu_cap seconds of CPU."""
    import resource
    resource.setrlimit(resource.RLIMIT_CPU, (int(cpu_cap), int(cpu_cap) + 5))
    import sympy as sp

    params = {name: sp.Symbol(name, real=True) for name in (spec.get("parameters") or {})}

    def length(v):
        if isinstance(v, str):
            neg = v.startswith("-")
            s = params[v.lstrip("-")]
            return -s if neg else s
        return sp.nsimplify(v)

    def angle(v):
        if isinstance(v, str):
            if v.endswith("deg"):
                return sp.Rational(v[:-3]) * sp.pi / 180
            return sp.sympify(v)
        return sp.nsimplify(v)

    def dh(a, alpha, d, theta):
        ct, st, ca, sa = sp.cos(theta), sp.sin(theta), sp.cos(alpha), sp.sin(alpha)
        return sp.Matrix([[ct, -st * ca, st * sa, a * ct],
                          [st, ct * ca, -ct * sa, a * st],
                          [0, sa, ca, d],
                          [0, 0, 0, 1]])

    n = len(spec["joints"])
    q = sp.symbols(f"q1:{n + 1}", real=True)
    cpu0, wall0 = time.process_time(), time.monotonic()
    last = [cpu0, wall0]

    def step(name):
        c, w = time.process_time(), time.monotonic()
        queue.put((name, c - last[0], w - last[1]))
        last[0], last[1] = c, w

    T = sp.eye(4)
    frames = [T]
    for i, j in enumerate(spec["joints"]):
        theta = angle(j.get("theta", 0))
        d = length(j.get("d", 0))
        if j["type"] == "revolute":
            theta = theta + q[i]
        else:
            d = d + q[i]
        T = T * dh(length(j.get("a", 0)), angle(j.get("alpha", 0)), d, theta)
        frames.append(T)
    step("forward kinematics")
    pe = T[:3, 3]
    cols = []
    for i, j in enumerate(spec["joints"]):
        z, o = frames[i][:3, 2], frames[i][:3, 3]
        if j["type"] == "revolute":
            cols.append(sp.Matrix.vstack(z.cross(pe - o), z))
        else:
            cols.append(sp.Matrix.vstack(z, sp.zeros(3, 1)))
    J = sp.Matrix.hstack(*cols)
    step("Jacobian")
    det = J.det()
    step("det")
    # A numeric check of the raw det before it is simplified: det at one random point vs the
    # determinant of J evaluated there.
    rng = random.Random(7)
    point = {s: rng.uniform(-3, 3) for s in q}
    point.update({params[k]: float(v) for k, v in (spec.get("parameters") or {}).items()})
    raw_val = float(det.subs(point).evalf())
    num_val = float(J.subs(point).evalf().det())
    step("numeric check")
    simp = sp.simplify(det)
    step("simplify")
    fac = sp.factor(simp)
    step("factor")
    fac_val = float(fac.subs(point).evalf())
    queue.put(("done", {"det_ops": sp.count_ops(det), "factored": str(fac)[:400], "factored_ops": sp.count_ops(fac),
                        "raw_det_at_point": raw_val, "numeric_det_at_point": num_val,
                        "factored_det_at_point": fac_val,
                        "total_cpu": time.process_time() - cpu0, "total_wall": time.monotonic() - wall0}))


def child_cpu(pid):
    """utime + stime of a live process, in seconds (from /proc)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def run_sympy(spec, cap, wall_cap):
    """Returns (steps, summary or None, wall s, CPU s used)."""
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    p = ctx.Process(target=sympy_det, args=(spec, queue, cap))
    t0 = time.monotonic()
    before = os.times()
    p.start()
    steps, summary, cpu = [], None, None
    while True:
        if time.monotonic() - t0 > wall_cap:
            break
        try:
            msg = queue.get(timeout=1.0)
        except Exception:
            c = child_cpu(p.pid)
            if c is not None:
                cpu = c
            if not p.is_alive() and queue.empty():
                break
            continue
        if msg[0] == "done":
            summary = msg[1]
            break
        steps.append(msg)
        print(f"    sympy {spec['name']}: {msg[0]} done, {msg[1]:.2f} s CPU", file=sys.stderr)
    wall = time.monotonic() - t0
    if p.is_alive():
        c = child_cpu(p.pid)
        cpu = c if c is not None else cpu
        p.kill()
    p.join()
    after = os.times()
    reaped = after.children_user - before.children_user + after.children_system - before.children_system
    if reaped > 0:
        cpu = reaped
    return steps, summary, wall, cpu


def kinegen_time(kinegen, spec_path, reps):
    walls, cpus = [], []
    for _ in range(reps):
        b = os.times()
        t0 = time.monotonic()
        subprocess.run([kinegen, "analyze", spec_path, "--quiet"], check=True, stdout=subprocess.DEVNULL)
        walls.append(time.monotonic() - t0)
        a = os.times()
        cpus.append(a.children_user - b.children_user + a.children_system - b.children_system)
    walls.sort()
    cpus.sort()
    return walls[len(walls) // 2], cpus[len(cpus) // 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--kinegen", default=os.path.join(ROOT, "build-bench", "generator", "kinegen"))
    ap.add_argument("--cap", type=float, default=300, help="CPU seconds per robot for SymPy")
    ap.add_argument("--wall-cap", type=float, default=0, help="wall seconds per robot (default 4 x --cap)")
    ap.add_argument("--reps", type=int, default=5, help="kinegen repetitions (median)")
    ap.add_argument("robots", nargs="*", default=["puma560", "ur5"])
    args = ap.parse_args()
    ensure_sympy()
    import sympy
    print(f"SymPy {sympy.__version__}, Python {sys.version.split()[0]}; cap {args.cap:.0f} s CPU "
          f"({args.wall_cap or 4 * args.cap:.0f} s wall) per robot.\n")
    print("| robot | SymPy steps (CPU s) | SymPy total | kinegen analyze (wall / CPU s) | SymPy / kinegen (CPU) | "
          "SymPy det checks |")
    print("| --- | --- | ---: | ---: | ---: | --- |")
    for name in args.robots:
        path = os.path.join(ROOT, "robots", f"{name}.yaml")
        spec = load_spec(path)
        kw, kc = kinegen_time(args.kinegen, path, args.reps)
        steps, summary, wall, cpu = run_sympy(spec, args.cap, args.wall_cap or 4 * args.cap)
        st = "; ".join(f"{s} {c:.2f}" for s, c, _ in steps)
        if summary:
            total = summary["total_cpu"]
            tot_s = f"{total:.1f} s CPU ({summary['total_wall']:.1f} s wall)"
            ratio = f"{total / kc:,.0f}×"
            chk = (f"raw det {summary['raw_det_at_point']:.6g}, factored {summary['factored_det_at_point']:.6g}, "
                   f"numeric {summary['numeric_det_at_point']:.6g} at one random point; factored form "
                   f"{summary['factored_ops']} ops (raw det {summary['det_ops']})")
        else:
            done_cpu = sum(c for _, c, _ in steps)
            where = ["forward kinematics", "Jacobian", "det", "numeric check", "simplify", "factor"][len(steps)]
            used = cpu if cpu is not None else 0.0
            tot_s = (f"did not finish: stopped in {where} after {used:.0f} s CPU ({wall:.0f} s wall; "
                     f"{done_cpu:.1f} s CPU before {where})")
            ratio = f"> {used / kc:,.0f}×"
            chk = "–"
        print(f"| {name} | {st} | {tot_s} | {kw:.3f} / {kc:.3f} | {ratio} | {chk} |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
