#!/usr/bin/env python3
"""Cross-check the C++ quadtwist against the independent Python reference of its docs.

For every case: run `QUADTWIST run SCENARIO --out DIR --no-plots [--set ...]`, read
DIR/timeseries.csv, DIR/scenario.yaml and DIR/summary.json, simulate the resolved
scenario with spec_reference.py and compare every logged row and the summary.

    python3 tests/crosscheck/crosscheck.py --quadtwist build-h5/quadtwist [--quick]
        [--only SUBSTRING] [--verbose] [--keep DIR]

Tolerances: position / angle columns (x, y, z, phi, theta, psi, their *_d, the raw
phi_cmd / theta_cmd) 1e-6 absolute (m, rad); t 1e-9; every other column 1e-6 relative to
the column's scale (max(1, max |value|)).  Summary: status, divergence time, samples run,
event counts, settling time (overall and per axis) must agree exactly (to 1e-9 s); final
and max lambda1 / lambda2, RMSE, IAE, ITAE, steady-window RMSE and max |e|, chattering
index, control energy and the final state to 1e-6 relative (positions/angles 1e-6 abs).
The resolved scenario.yaml is also checked against an independent resolution of the
input (preset + --set, or the random scenario file) so loader errors cannot hide.

Layers (docs/realistic-world.md#wind wind, docs/realistic-world.md#rotors-and-motors rotors, docs/realistic-world.md#sensors sensors, docs/realistic-world.md#random-numbers seeds, docs/scenario-reference.md#presets presets paper-wind and
paper-realistic): the reference predicts which extra columns exist (wind_x..z when the
wind is not identically zero; f1..f4, u*_alloc, u*_act with `actuators.model: rotors`;
y_x..y_dpsi with `sensors.model: noisy`); a missing or unexpected column is a mismatch.
y_x..y_psi are compared like positions / angles (1e-6 abs), the others relatively.
Summary: metrics.max_tilt_deg, metrics.saturation_share (a count / samples: exact) and
metrics.rotor_chattering.f1..f4 (1e-6 relative).  Before any case, the unit checks of
selftest_layers.py run (Philox4x32-10 KATs, Dryden discretization, px4 desaturation hand
cases, motor lag, sensor indices); a failure there fails the run.  Random scenarios: the
first 3 (--quick) / 10 are the layer-free ones of the earlier versions; the others add
random layers (wind mean / gusts / Dryden, rotors x|plus clip|px4 with random limits
and lag, noisy sensors with random rate / delay / std / bias, random 64-bit seeds).

Rounding sensitivity: near s = 0, sign(s) and sig(s)^1/2 can amplify rounding
differences exponentially (discrete super-twisting chatter).  When a value is out of
tolerance, the reference is re-run three times with rounding-level perturbations (RK4
sum rounded differently; 1e-13 relative state noise, two patterns).  If one of them moves
that column by at least 1/3 of the C++ deviation (and summary values derived from such a
column), the difference is reported as "rounding-sensitive" and the case as PASS*;
otherwise it is a MISMATCH.  Exit 0 if no case has a MISMATCH, 1 otherwise.
"""
import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import spec_reference as R  # noqa: E402

ABS_COLS = {'x', 'y', 'z', 'phi', 'theta', 'psi', 'x_d', 'y_d', 'z_d', 'phi_d', 'theta_d',
            'psi_d', 'phi_cmd', 'theta_cmd', 'y_x', 'y_y', 'y_z', 'y_phi', 'y_theta', 'y_psi'}
ABS_TOL = 1e-6
REL_TOL = 1e-6
T_TOL = 1e-9
# columns docs/metrics.md#outputs-of-a-run requires (plus the raw-command columns the C++ writes, compared if present)
REQUIRED = R.COLUMNS[:43]


from crosscheck_cases import *  # noqa: E402,F401,F403
from crosscheck_resolve import *  # noqa: E402,F401,F403


# ----------------------------------------------------------------------------------------
# Running and comparing
# ----------------------------------------------------------------------------------------

def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(',')
        rows = []
        for line in f:
            line = line.rstrip('\n')
            if not line:
                continue
            rows.append([None if c == '' else float(c) for c in line.split(',')])
    return header, rows


def run_cpp(qt, src, sets, out):
    cmd = [qt, 'run', src, '--out', out, '--no-plots', '--no-html']
    for s in sets:
        cmd += ['--set', s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr, cmd



def ref_scalars(sc, res):
    """Flat dict of the summary quantities the reference computes."""
    out = {'status': res.status, 'divergence.time': res.divergence_time,
           'samples_run': res.samples_run, 'rows': len(res.rows),
           'metrics.settling_time': res.metrics['settling_time']}
    for kname, v in res.events.items():
        out['events.' + kname] = v
    for a in R.AXES:
        for key, v in res.metrics['axes'][a].items():
            out['axes.%s.%s' % (a, key)] = v
    for grp in ('chattering', 'energy'):
        for uname, v in res.metrics[grp].items():
            out['%s.%s' % (grp, uname)] = v
    if sc.ctype == 'astsmc':
        for lam in ('lambda1', 'lambda2'):
            for which in ('final', 'max'):
                for a in R.AXES:
                    out['%s.%s.%s' % (lam, which, a)] = res.metrics[lam + '_' + which][a]
    elif sc.ctype == 'stsmc':
        for lam, vals in (('lambda1', sc.st_lambda1), ('lambda2', sc.st_lambda2)):
            for which in ('final', 'max'):
                for i, a in enumerate(R.AXES):
                    out['%s.%s.%s' % (lam, which, a)] = vals[i]
    names = ['x', 'y', 'z', 'phi', 'theta', 'psi', 'vx', 'vy', 'vz', 'dphi', 'dtheta', 'dpsi']
    for i, n in enumerate(names):
        out['final_state.' + n] = res.final_state[i]
    met = res.metrics
    out['metrics.max_tilt_deg'] = met['max_tilt_deg']
    out['metrics.limited_share'] = met['limited_share']
    if 'saturation_share' in met:
        out['metrics.saturation_share'] = met['saturation_share']
        for fn, v in met['rotor_chattering'].items():
            out['rotor_chattering.' + fn] = v
    return out


EXACT_KEYS = ('status', 'samples_run', 'rows')


def cpp_scalars(summ, nrows):
    met = summ.get('metrics', {}) or {}
    div = summ.get('divergence')
    out = {'status': summ.get('status'), 'divergence.time': div.get('time') if div else None,
           'samples_run': summ.get('samples_run'), 'rows': nrows,
           'metrics.settling_time': met.get('settling_time')}
    for kname, v in (summ.get('events') or {}).items():
        out['events.' + kname] = v
    for a, d in (met.get('axes') or {}).items():
        for key, v in d.items():
            out['axes.%s.%s' % (a, key)] = v
    for grp in ('chattering', 'energy'):
        for uname, v in (met.get(grp) or {}).items():
            out['%s.%s' % (grp, uname)] = v
    for lam in ('lambda1', 'lambda2'):
        for which, d in (met.get(lam) or {}).items():
            for a, v in (d or {}).items():
                out['%s.%s.%s' % (lam, which, a)] = v
    for n, v in (summ.get('final_state') or {}).items():
        out['final_state.' + n] = v
    for key in ('max_tilt_deg', 'saturation_share', 'limited_share'):
        if key in met:
            out['metrics.' + key] = met[key]
    for fn, v in (met.get('rotor_chattering') or {}).items():
        out['rotor_chattering.' + fn] = v
    return out


def scalar_dev(key, a, b):
    """Deviation and tolerance of one summary quantity (a = C++, b = reference)."""
    if a is None or b is None or isinstance(a, str) or isinstance(b, str) or \
            key in EXACT_KEYS or key.startswith('events.'):
        return (0.0 if a == b else math.inf), 0.0
    if not (math.isfinite(a) and math.isfinite(b)):
        return (0.0 if (a == b or (math.isnan(a) and math.isnan(b))) else math.inf), 0.0
    d = abs(a - b)
    if key.endswith('settling_time') or key == 'divergence.time':
        return d, 1e-9
    if key.startswith('final_state.') and key.split('.')[1] in ABS_COLS:
        return d, ABS_TOL
    return d, REL_TOL * max(1.0, abs(a), abs(b))


def column_devs(crow, chead, rrows, nrow, rcols):
    """Per column: (max |diff|, tol, first bad row, worst row, empty-status)."""
    idx = {name: i for i, name in enumerate(chead)}
    out = {}
    for j, col in enumerate(rcols):
        if col not in idx:
            continue
        ci = idx[col]
        cv = [crow[k][ci] for k in range(nrow)]
        pv = [rrows[k][j] for k in range(nrow)]
        empt_c = all(v is None for v in cv)
        empt_p = all(v is None for v in pv)
        if empt_c and empt_p:
            out[col] = (None, None, None, None, 'empty')
            continue
        if empt_c != empt_p or any((a is None) != (b is None) for a, b in zip(cv, pv)):
            out[col] = (math.inf, 0.0, 0, 0, 'empty cells differ (C++ empty: %s, ref empty: %s)'
                        % (empt_c, empt_p))
            continue
        if col == 't':
            tol = T_TOL
        elif col in ABS_COLS:
            tol = ABS_TOL
        elif col == 'tilt_deg':
            # degrees; acos is ill-conditioned near zero tilt (one ulp of the cosine there is
            # 8.5e-7 deg), so the angle tolerance in degrees
            tol = math.degrees(ABS_TOL)
        else:
            tol = REL_TOL * max([1.0] + [abs(v) for v in cv if math.isfinite(v)])
        worst, kworst, first_bad = 0.0, 0, None
        for k in range(nrow):
            d = abs(cv[k] - pv[k])
            if not d <= tol and first_bad is None:
                first_bad = k
            if not d <= worst:
                worst, kworst = d, k
        out[col] = (worst, tol, first_bad, kworst, '')
    return out


NRAND_QUICK, NPLAIN_QUICK = 8, 3
NRAND_FULL, NPLAIN_FULL = 30, 10
NOISE = 1e-13
SENS_FACTOR = 3.0

def compare(qt, c, workdir, verbose=False):
    out = os.path.join(workdir, 'run')
    if os.path.isdir(out):
        shutil.rmtree(out)
    t0 = time.time()
    rc, text, cmd = run_cpp(qt, c['src'], c['sets'], out)
    t_cpp = time.time() - t0
    problems = []     # real mismatches
    sensitive = []    # mismatches a 1e-13 perturbation of the reference reproduces
    report = {'name': c['name'], 'problems': problems, 'sensitive': sensitive}
    if rc not in (0, 3):
        problems.append('C++ run failed (exit %d): %s' % (rc, text.strip()))
        return report
    chead, crow = read_csv(os.path.join(out, 'timeseries.csv'))
    with open(os.path.join(out, 'summary.json')) as f:
        summ = json.load(f)
    sc = R.load_scenario(os.path.join(out, 'scenario.yaml'))
    problems.extend(resolution_diffs(resolve_input(c['src'], c['sets']), sc))
    t0 = time.time()
    res = R.simulate(sc)
    t_py = time.time() - t0
    report['t_cpp'], report['t_py'] = t_cpp, t_py
    report['rows'] = (len(crow), len(res.rows))
    want_rc = 0 if res.status == 'ok' else 3
    # summary.json `faults`: the times each fault became active and inactive
    # (docs/realistic-world.md#faults), exactly on the sample grid
    cfaults = summ.get('faults') or []
    if len(cfaults) != len(res.faults):
        problems.append('summary faults: C++ lists %d, reference %d' % (len(cfaults), len(res.faults)))
    for fi, (cf, rf) in enumerate(zip(cfaults, res.faults)):
        for key in ('type', 'active_from', 'active_until'):
            a, b = cf.get(key), rf[key]
            same = (a == b) if (a is None or b is None or isinstance(a, str)) else abs(a - b) <= 1e-9
            if not same:
                problems.append('summary faults[%d].%s: C++ %r, reference %r' % (fi, key, a, b))
    for col in REQUIRED:
        if col not in chead:
            problems.append('column %s missing from timeseries.csv' % col)
    nrow = min(len(crow), len(res.rows))
    for col in res.columns[len(R.COLUMNS):]:
        if col not in chead:
            problems.append('column %s (a layer that is on) missing from timeseries.csv' % col)
    for col in chead:
        if col not in res.columns:
            problems.append('column %s in timeseries.csv, not expected by the reference' % col)
    cols = column_devs(crow, chead, res.rows, nrow, res.columns)
    report['table'] = cols
    rs = ref_scalars(sc, res)
    cs = cpp_scalars(summ, len(crow))
    report['divergence'] = (cs['divergence.time'], rs['divergence.time'])
    report['settling'] = (cs['metrics.settling_time'], rs['metrics.settling_time'])
    bad_cols = [col for col, v in cols.items() if v[0] is not None and not v[0] <= v[1]]
    bad_keys = []
    for key, rv in rs.items():
        if key not in cs:
            problems.append('summary key %s missing from summary.json' % key)
            continue
        d, tol = scalar_dev(key, cs[key], rv)
        if not d <= tol:
            bad_keys.append(key)
    rc_bad = rc != want_rc
    ncols, nscal, nstatus = {}, {}, set()
    if bad_cols or bad_keys or rc_bad:
        # Is the difference within what rounding-level perturbations of the reference
        # itself produce?  (sign(s) and sig(s)^1/2 near s = 0 can amplify rounding
        # exponentially.)  Three perturbed references: the RK4 sum rounded differently,
        # and two patterns of 1e-13 relative noise on the state; a mismatch counts as
        # rounding-sensitive when one of them deviates from the reference by at least
        # 1/SENS_FACTOR of the C++ deviation, with the same number of rows.
        for kw in ({'variant': 1}, {'noise': NOISE}, {'noise': NOISE, 'noise_pattern': 1}):
            pr = R.simulate(sc, **kw)
            nstatus.add(pr.status)
            if len(pr.rows) == len(res.rows):
                for col, v in column_devs(res.rows, res.columns, pr.rows, len(res.rows),
                                          res.columns).items():
                    if v[0] is not None:
                        ncols[col] = max(ncols.get(col, 0.0), v[0])
            for key, v in ref_scalars(sc, pr).items():
                d, _ = scalar_dev(key, v, rs[key])
                if d >= nscal.get(key, (-1.0, None))[0]:
                    nscal[key] = (d, v)
    sens_cols = set()
    for col in bad_cols:
        worst, tol, fb, kw, extra = cols[col]
        if extra:
            msg = 'column %s: %s' % (col, extra)
        else:
            msg = ('column %s: max |diff| %.3g > tol %.3g; first > tol at t=%.6g (C++ %.17g, '
                   'ref %.17g); worst at t=%.6g' % (col, worst, tol, crow[fb][0],
                                                    crow[fb][chead.index(col)],
                                                    res.rows[fb][res.columns.index(col)],
                                                    crow[kw][0]))
        nd = ncols.get(col)
        if not extra and nd is not None and nd * SENS_FACTOR >= worst:
            sensitive.append(msg + ' -- a rounding-level perturbation of the reference moves '
                             'it by %.3g' % nd)
            sens_cols.add(col)
        else:
            problems.append(msg + ('' if nd is None else
                                   ' (rounding-level perturbations of the reference: %.3g)'
                                   % nd))
    for key in bad_keys:
        msg = '%s: C++ %r, reference %r' % (key, cs[key], rs[key])
        dn, vn = nscal.get(key, (0.0, None))
        dc, _ = scalar_dev(key, cs[key], rs[key])
        src = source_columns(key)
        if src & sens_cols:
            sensitive.append(msg + ' -- derived from column(s) %s, which are rounding-sensitive'
                             % ', '.join(sorted(src & sens_cols)))
        elif dn > 0 and dn * SENS_FACTOR >= dc:
            sensitive.append(msg + ' -- a rounding-level perturbation of the reference gives %r'
                             % (vn,))
        else:
            problems.append(msg)
    if rc_bad:
        msg = 'exit code: C++ %d, reference %d' % (rc, want_rc)
        if nstatus - {res.status}:
            sensitive.append(msg)
        else:
            problems.append(msg)
    return report


def case_summary(rep):
    """Max deviations of one case: position/angle columns (absolute) and the other
    columns (relative to the column scale)."""
    out = {'name': rep['name'], 'result': 'FAIL' if rep['problems'] else
           ('PASS*' if rep['sensitive'] else 'PASS'),
           'problems': rep['problems'], 'sensitive': rep['sensitive']}
    pa, ot = (0.0, None), (0.0, None)
    for col, (worst, tol, fb, kw, extra) in rep.get('table', {}).items():
        if worst is None or col == 't':
            continue
        if col in ABS_COLS:
            pa = max(pa, (worst, col), key=lambda v: v[0])
        else:
            ot = max(ot, (worst / tol * REL_TOL, col), key=lambda v: v[0])
    out['max_abs_pos_angle'], out['max_rel_other'] = pa, ot
    out['divergence'] = rep.get('divergence')
    out['settling'] = rep.get('settling')
    out['rows'] = rep.get('rows')
    return out


def print_report(rep, verbose):
    ok = not rep['problems']
    print('=' * 96)
    print('%s  %s' % ('FAIL' if not ok else ('PASS*' if rep['sensitive'] else 'PASS'),
                      rep['name']))
    if 'rows' in rep:
        cd, rd = rep['divergence']
        print('  rows C++/ref %d/%d   C++ %.2fs  ref %.2fs   divergence C++ %s ref %s   '
              'settling C++ %s ref %s' % (rep['rows'][0], rep['rows'][1], rep['t_cpp'],
                                          rep['t_py'], cd, rd, rep['settling'][0],
                                          rep['settling'][1]))
    if 'table' in rep:
        cells = []
        for col, (worst, tol, fb, kw, extra) in rep['table'].items():
            if worst is None:
                cells.append('%-13s %9s %-4s' % (col, extra[:9], ''))
            else:
                cells.append('%-13s %9.2e %-4s' % (col, worst, '' if worst <= tol else '!!'))
        per = 4
        for i in range(0, len(cells), per):
            print('  ' + ' | '.join(cells[i:i + per]))
        print('  (tolerances: position/angle columns %.0e abs, t %.0e, others %.0e x max(1, '
              'max|col|))' % (ABS_TOL, T_TOL, REL_TOL))
    for p in rep.get('sensitive', []):
        print('  rounding-sensitive (not counted as a mismatch): ' + p)
    for p in rep['problems'][:40 if not verbose else None]:
        print('  MISMATCH: ' + p)
    if len(rep['problems']) > 40 and not verbose:
        print('  ... %d more' % (len(rep['problems']) - 40))


def main():
    ap = argparse.ArgumentParser(description='cross-check quadtwist against spec_reference.py')
    ap.add_argument('--quadtwist', required=True, help='path to the quadtwist binary')
    ap.add_argument('--quick', action='store_true', help='CI subset (about 2 min on 2 cores)')
    ap.add_argument('--only', help='run only cases whose name contains this text')
    ap.add_argument('--random', type=int, default=None,
                    help='number of random scenarios (default %d, --quick %d)' % (NRAND_FULL, NRAND_QUICK))
    ap.add_argument('--seed', type=int, default=20240611)
    ap.add_argument('--verbose', action='store_true')
    ap.add_argument('--keep', help='keep the work directory here')
    ap.add_argument('--json', help='also write a per-case summary (max deviations) here')
    a = ap.parse_args()
    qt = os.path.abspath(a.quadtwist)
    t_start = time.time()
    # unit checks of the reference's layers first (Philox KATs, Dryden discretization,
    # px4 desaturation, motor lag, sensor indices): a broken oracle must not pass
    import selftest_layers
    print('self-test of spec_reference.py (selftest_layers.py):')
    selftest_ok = selftest_layers.run(long=False)
    cases = [c for c in fixed_cases() if (c['quick'] or not a.quick)]
    nrand = a.random if a.random is not None else (NRAND_QUICK if a.quick else NRAND_FULL)
    # the first NPLAIN random scenarios are those of the earlier versions (no layers)
    nplain = min(nrand, NPLAIN_QUICK if a.quick else NPLAIN_FULL)
    work = a.keep or tempfile.mkdtemp(prefix='qt_crosscheck_')
    os.makedirs(work, exist_ok=True)
    rng = random.Random(a.seed)
    for i in range(nrand):
        sd = random_scenario(rng, i)
        on = random_layers(random.Random(a.seed * 1000 + i), sd) if i >= nplain else 'none'
        path = os.path.join(work, 'random%d.yaml' % i)
        with open(path, 'w') as f:
            json.dump(sd, f)   # JSON is flow-style YAML
        desc = '%s/%s/%s' % (sd['controller']['type'], sd['reference']['type'],
                             sd['vehicle']['coupling'])
        if on != 'none':
            desc += ', layers: ' + on + ('' if 'actuators' in sd or 'rotors' not in on
                                         else ' (no rotors: coupling none)')
        cases.append(case('random #%d (seed %d: %s)' % (i, a.seed, desc), path))
    if a.only:
        cases = [c for c in cases if a.only in c['name']]
    nfail = nsens = 0
    summary = []
    for c in cases:
        try:
            rep = compare(qt, c, work, a.verbose)
        except Exception as exc:  # a crash in the harness is a failure, not a pass
            import traceback
            traceback.print_exc()
            rep = {'name': c['name'], 'problems': ['harness error: %r' % (exc,)],
                   'sensitive': []}
        print_report(rep, a.verbose)
        if c['note']:
            print('  note: ' + c['note'])
        summary.append(case_summary(rep))
        if rep['problems']:
            nfail += 1
        elif rep['sensitive']:
            nsens += 1
        sys.stdout.flush()
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    print('=' * 96)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(summary, f, indent=1)
    print('%d case(s), %d failed, %d passed only within rounding sensitivity (PASS*), %.1f s'
          % (len(cases), nfail, nsens, time.time() - t_start))
    if not selftest_ok:
        print('self-test of the reference FAILED (see the top of this output)')
    return 1 if (nfail or not selftest_ok) else 0


if __name__ == '__main__':
    sys.exit(main())
