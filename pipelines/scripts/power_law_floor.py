"""The experiments' own scatter as a baseline for the calibration: a two-parameter power law of the impact
velocity, fitted to the experiments themselves, separately for the relative shortening dL/L0 and for the
radial strain eps = Df/D0 - 1, by the calibration's own measure (mean |relative error| over the shots).

In sample it is the best any law y = c v^n can do on these shots; left out, the error the experiments' own
scatter leaves to a smooth two-parameter law of velocity. A model calibrated on the same shots that scores
below the cross-validated figure is fitting the scatter, not the physics (docs/model.md §5.1)."""
import itertools


def _best_c(a):
    """argmin_c sum |c a_i - 1| (a_i > 0): the weighted median of 1/a_i with weights a_i."""
    pts = sorted((1.0 / x, x) for x in a)
    half, acc = sum(a) / 2, 0.0
    for p, w in pts:
        acc += w
        if acc >= half:
            return p
    return pts[-1][0]


def fit(v, y, n_lo=0.0, n_hi=5.0, step=1e-3):
    """(c, n) minimising mean |c v^n / y - 1| (every y > 0): exact in c for each n, a grid in n refined once."""
    if min(y) <= 0:
        raise ValueError("a power law needs every value positive: %s" % min(y))
    def score(n):
        a = [vi ** n / yi for vi, yi in zip(v, y)]
        c = _best_c(a)
        return sum(abs(c * ai - 1) for ai in a), c
    best = min((score(n_lo + i * step) + (n_lo + i * step,) for i in range(int(round((n_hi - n_lo) / step)) + 1)))
    n0 = best[2]
    fine = min(score(n0 + (i - 100) * step / 100) + (n0 + (i - 100) * step / 100,) for i in range(201))
    return fine[1], fine[2]


def predictions(rows, keep):
    """Per row, (dL/L0, eps) of the two laws fitted on the rows whose velocity is in `keep`."""
    v = lambda r: float(r["velocity_m_s"])
    dl = lambda r: (float(r["L0_exp_mm"]) - float(r["Lf_exp_mm"])) / float(r["L0_exp_mm"])
    ep = lambda r: float(r["Df_exp_mm"]) / float(r["D0_exp_mm"]) - 1
    fit_rows = [r for r in rows if v(r) in keep]
    laws = [fit([v(r) for r in fit_rows], [g(r) for r in fit_rows]) for g in (dl, ep)]
    return [tuple(c * v(r) ** n for c, n in laws) for r in rows], laws


def shot_of(r, pred):
    """(Lf, Df) in mm of the experiment's rod deformed as the laws predict."""
    L0, D0 = float(r["L0_exp_mm"]), float(r["D0_exp_mm"])
    return L0 * (1 - pred[0]), D0 * (1 + pred[1])


def baselines(rows, cv_k, shot_errors):
    """(in-sample per-shot errors, leave-k-out per-shot errors, {"shortening": (c, n), "radial_strain": (c, n)});
    None when fewer than three shots leave a law nothing to be scored on."""
    if len(rows) < 3:
        return None
    vs = [float(r["velocity_m_s"]) for r in rows]
    pred, laws = predictions(rows, set(vs))
    ins = [shot_errors(*shot_of(r, p), r) for r, p in zip(rows, pred)]
    cv = []
    if 0 < cv_k <= len(rows) - 2:
        for out in itertools.combinations(range(len(rows)), cv_k):
            keep = {vs[i] for i in range(len(rows)) if i not in out}
            p_out, _ = predictions(rows, keep)
            cv += [shot_errors(*shot_of(rows[i], p_out[i]), rows[i]) for i in out]
    return ins, cv, {"shortening": laws[0], "radial_strain": laws[1]}

