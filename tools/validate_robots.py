#!/usr/bin/python3
"""Dev script: validates the robot specs in robots/ numerically.

  /usr/bin/python3 tools/validate_robots.py [robots dir]

Every spec is loaded with the independent contract checker's DH code
(/work/shared/contract-check/dhnum.py, or $DHNUM_DIR) and checked:
  * schema basics (name, convention, joint types, task rows, limits, symbolic
    non-zero link lengths, every value parses as dhnum parses it);
  * at N random configurations (numpy default_rng, fixed seed), the numeric
    task-Jacobian determinant against a known closed form, up to one global
    sign per robot that must hold at every configuration (rel. tol. 1e-9);
  * for the seed arms, numeric rank < 6 everywhere; for iiwa7, the generic rank
    of the 6x7 Jacobian.
Exits 1 if anything fails.
"""
import math, os, re, sys
import numpy as np
import sympy
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.environ.get('DHNUM_DIR', '/work/shared/contract-check'))
import dhnum  # noqa: E402

SEED = 20240611
N = 200
RTOL = 1e-9

# Known closed forms of det(task Jacobian), in joint names q1..qn and parameter names.
# cij = cos(qi+qj), sijk = sin(qi+qj+qk).
FORMULAS = {
    'stanford': 'q3**2*sin(q2)*sin(q5)',
    'puma560':  'a2*sin(q5)*(d4*cos(q3) + a3*sin(q3))*(a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3))',
    'ur5':      'a2*a3*sin(q3)*sin(q5)*(a2*cos(q2) + a3*cos(q2+q3) + d5*sin(q2+q3+q4))',
    'rx90':     'D3*RL4*cos(q3)*sin(q5)*(D3*cos(q2) + RL4*sin(q2+q3))',
    'scara':    'L1*L2*sin(q2)',
    'planar3r': 'L1*L2*sin(q2)',
}
# Robots that must be singular everywhere (rank < square size at every configuration).
SINGULAR = {'seed_rrrrrp', 'seed_rrrrrr'}
# Non-square robots: expected generic rank.
RANK = {'iiwa7': 6}

NAME_RE = re.compile(r'^[a-z][a-z0-9_]*$')
ROWS = ['vx', 'vy', 'vz', 'wx', 'wy', 'wz']


def schema_problems(path, r):
    """Schema checks that dhnum does not do itself. Returns a list of problems."""
    spec, out = r.spec, []
    base = os.path.splitext(os.path.basename(path))[0]
    if not NAME_RE.match(str(spec.get('name', ''))):
        out.append(f'bad name {spec.get("name")!r}')
    if spec.get('name') != base:
        out.append(f'name {spec.get("name")!r} != file name {base!r}')
    if spec.get('convention', 'standard') not in ('standard', 'modified'):
        out.append(f'bad convention {spec.get("convention")!r}')
    rows = spec.get('task_rows', ROWS)
    if not rows or any(x not in ROWS for x in rows) or len(set(rows)) != len(rows):
        out.append(f'bad task_rows {rows}')
    params = r.params
    for k, v in params.items():
        if not isinstance(v, (int, float)):
            out.append(f'parameter {k} has non-numeric default {v!r}')
    used = set()
    for i, (j, pj) in enumerate(zip(spec['joints'], r.joints), 1):
        if j['type'] not in ('revolute', 'prismatic'):
            out.append(f'joint {i}: bad type {j["type"]!r}')
        unknown = set(j) - {'type', 'a', 'alpha', 'd', 'theta', 'name', 'limits'}
        if unknown:
            out.append(f'joint {i}: unknown keys {sorted(unknown)}')
        for key in ('a', 'd'):          # non-zero link lengths must be symbolic
            v = j.get(key, 0)
            if isinstance(v, (int, float)):
                if v != 0:
                    out.append(f'joint {i}: {key} = {v} is a literal, not a parameter')
            else:
                s = str(v).strip().lstrip('-').strip()
                if s not in params:
                    out.append(f'joint {i}: {key} = {v!r} is not a parameter name')
                used.add(s)
        lim = j.get('limits')
        if j['type'] == 'prismatic' and lim is None:
            out.append(f'joint {i}: prismatic joint without limits')
        if lim is not None:
            try:
                if j['type'] == 'prismatic':   # dhnum.random_q does float(lim[k])
                    lo, hi = float(lim[0]), float(lim[1])
                else:
                    lo, hi = dhnum.angle(lim[0], params), dhnum.angle(lim[1], params)
                if len(lim) != 2 or not lo < hi:
                    out.append(f'joint {i}: bad limits {lim}')
            except Exception as e:  # noqa: BLE001
                out.append(f'joint {i}: limits {lim} do not parse: {e}')
    unused = set(params) - used
    if unused:
        out.append(f'unused parameters {sorted(unused)}')
    return out


def describe_joints(r):
    return '; '.join(
        f'{j["type"][0].upper()} a={j["a"]:.6g} al={math.degrees(j["alpha"]):.6g}deg '
        f'd={j["d"]:.6g} th={math.degrees(j["theta"]):.6g}deg' for j in r.joints)


def check(path, rng):
    r = dhnum.Robot(path)
    probs = schema_problems(path, r)
    names = [j['name'] for j in r.joints]
    qs = [dhnum.random_q(r, rng) for _ in range(N)]
    Js = [dhnum.task_jacobian(r, q) for q in qs]
    m, n = Js[0].shape
    ranks = [dhnum.numeric_rank(J)[0] for J in Js]
    generic = max(ranks)
    info = f'{m}x{n}, generic rank {generic} (min {min(ranks)} over {N})'

    if r.name in FORMULAS:
        if m != n:
            probs.append(f'expected a square task Jacobian, got {m}x{n}')
            return r, probs, info
        syms = {k: sympy.Symbol(k) for k in names + list(r.params)}
        expr = sympy.sympify(FORMULAS[r.name], locals=syms)
        f = sympy.lambdify([syms[k] for k in names + list(r.params)], expr, 'math')
        pv = [float(v) for v in r.params.values()]
        dets = np.array([np.linalg.det(J) for J in Js])
        vals = np.array([f(*q, *pv) for q in qs])
        k = int(np.argmax(np.abs(vals)))
        sign = 1 if dets[k] * vals[k] > 0 else -1
        err = np.abs(dets - sign * vals) / np.maximum(np.abs(dets), np.abs(vals))
        bad = np.flatnonzero(err > RTOL)
        info += f', det = {"+" if sign > 0 else "-"}({FORMULAS[r.name]}), max rel err {err.max():.1e}'
        if len(bad):
            # Is it just the other sign at those configurations?
            flip = np.abs(dets + sign * vals) / np.maximum(np.abs(dets), np.abs(vals))
            probs.append(f'det formula off at {len(bad)}/{N} configurations '
                         f'(of which {(flip[bad] <= RTOL).sum()} match the opposite sign), e.g. '
                         f'q={np.round(qs[bad[0]], 4).tolist()}: det {dets[bad[0]]:.6g}, formula {vals[bad[0]]:.6g}')
        if generic != n:
            probs.append(f'expected generic rank {n}, SVD says {generic}')
    elif r.name in SINGULAR:
        if max(ranks) >= min(m, n):
            probs.append(f'expected rank < {min(m, n)} everywhere, but rank {max(ranks)} found')
        smin = max(np.linalg.svd(J, compute_uv=False)[-1] for J in Js)
        info += f', largest smallest singular value {smin:.1e}'
    elif r.name in RANK:
        if generic != RANK[r.name]:
            probs.append(f'expected generic rank {RANK[r.name]}, SVD says {generic}')
    else:
        probs.append('no check known for this robot')
    return r, probs, info


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, 'robots')
    paths = sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith('.yaml'))
    rng = np.random.default_rng(SEED)
    nbad = 0
    for p in paths:
        try:
            r, probs, info = check(p, rng)
        except Exception as e:  # noqa: BLE001
            print(f'FAIL {os.path.basename(p)}: does not load with dhnum.Robot: {type(e).__name__}: {e}')
            nbad += 1
            continue
        status = 'ok  ' if not probs else 'FAIL'
        print(f'{status} {r.name:12s} {r.conv:8s} n={r.n} rows={r.task_rows}: {info}')
        print(f'       {describe_joints(r)}')
        for pr in probs:
            print(f'       - {pr}')
        nbad += bool(probs)
    print(f'{len(paths) - nbad}/{len(paths)} specs ok (seed {SEED}, {N} configurations each)')
    return 1 if nbad else 0


if __name__ == '__main__':
    sys.exit(main())
