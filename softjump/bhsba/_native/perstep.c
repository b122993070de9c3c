/* The BH-SBA per-step driver (SpineDriver(per_step=True).apply) and the crawler's directional
 * pads (crawl.DirectionalFeet.update) before every mj_step, in C: the same operations in the
 * same order as the Python reference (IEEE doubles, no FMA contraction), so the same numbers.
 * Runs the physics steps between two supply steps; Python keeps the supply (softjump.bhsba.native). */
#include <math.h>
#include <mujoco/mujoco.h>

typedef struct {
  int njnt;
  const int *dof, *qadr, *ctrl;
  /* _ScalarTorque */
  const int *n_act, *spine;
  const double *ei, *ea_l, *length, *tau_r;
  /* _FaceTorque, flat tables: joint i's angles at angles[angles_off[i]], n_angles[i] of them */
  int angle_dependent;
  const int *n_angles, *angles_off, *n_grid, *grid_off, *rows_off, *has_slopes, *slopes_off;
  const double *angles, *grid, *rows, *slopes;
  double *bend, *theta;
  /* DirectionalFeet (npads 0: none) */
  int npads;
  const int *pad_geom, *pad_index; /* pad_index: per geom, -1 if not a pad */
  int floor;
  double ax, ay, az, grip, slide;
  int every;
  int *calls;
  double *loads; /* npads scratch */
  /* supply countdown */
  double dt;
  double *until;
  /* held mode: the supply step and the hold (SpineDriver._supply_step, _hold) */
  double supply_interval;
  const double *command; /* 2 per joint */
  double *felt;          /* 2 per joint, in and out */
  double *volume;        /* 2 per joint: the faces' volumes at the last supply step */
  int *has_volume;
  const double *base_volume; /* 2 per joint */
  const int *vol_kind;       /* 0: n slope theta; 1: n curve(theta) */
  const double *vol_slope;
  const int *n_curve, *curve_off;
  const double *curve_angles, *curve_rate, *curve_volume;
  double tau, flow_max, p0, orifice_drop;
  int orifice;
  const int *jnt;
  const double *k0, *ref0, *b0;
} Kernel;

int softjump_perstep(const Kernel *K, mjModel *m, mjData *d, int n);

static int bisect_right(const double *a, int n, double x) {
  int lo = 0, hi = n;
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    if (x < a[mid]) hi = mid; else lo = mid + 1;
  }
  return lo;
}

static double interp(const double *xs, const double *ys, int n, double x) {
  if (x <= xs[0]) return ys[0];
  if (x >= xs[n - 1]) return ys[n - 1];
  int k = bisect_right(xs, n, x) - 1;
  double f = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return ys[k] + f * (ys[k + 1] - ys[k]);
}

static double face(const Kernel *K, int i, double p, double theta) {
  if (p <= 0.0) return 0.0;
  int ng = K->n_grid[i];
  const double *grid = K->grid + K->grid_off[i];
  const double *rows = K->rows + K->rows_off[i];
  int na = K->n_angles[i];
  if (na == 0) return interp(grid, rows, ng, p);
  const double *a = K->angles + K->angles_off[i];
  /* min(max(theta, lo), hi) as Python's: the first argument kept on ties */
  double th = theta < a[0] ? a[0] : theta;
  th = th > a[na - 1] ? a[na - 1] : th;
  int j = bisect_right(a, na, th) - 1;
  if (j < 0) j = 0;
  if (j > na - 2) j = na - 2;
  double w = (th - a[j]) / (a[j + 1] - a[j]);
  if (K->has_slopes[i] && p <= grid[ng - 1]) {
    const double *s = K->slopes + K->slopes_off[i];
    return p * (s[j] + w * (s[j + 1] - s[j]));
  }
  double lo = interp(grid, rows + j * ng, ng, p);
  double hi = interp(grid, rows + (j + 1) * ng, ng, p);
  return lo + w * (hi - lo);
}

static void torque_and_stiffness(const Kernel *K, int i, double theta, double *tq, double *st) {
  double n = (double)K->n_act[i];
  if (!K->spine[i]) {
    double k = n * K->ei[i] / K->length[i];
    *tq = k * theta;
    *st = k;
    return;
  }
  double t = tan(0.5 * theta);
  double t2 = t * t;
  double bend = K->ei[i] * 2.0 * t * (1.0 + t2) / K->length[i];
  double dbend = K->ei[i] * (1.0 + 3.0 * t2) * (1.0 + t2) / K->length[i];
  double a = fabs(theta), eps, deps, ddeps;
  if (a < 1e-3) {
    eps = a * a / 12.0; deps = a / 6.0; ddeps = 1.0 / 6.0;
  } else {
    double u = 0.5 * a;
    double cot = 1.0 / tan(u);
    double csc2 = 1.0 + cot * cot;
    eps = 1.0 - u * cot;
    deps = 0.5 * (u * csc2 - cot);
    ddeps = 0.5 * csc2 * eps;
  }
  double stretch = K->ea_l[i] * eps * copysign(deps, theta);
  double dstretch = K->ea_l[i] * (deps * deps + eps * ddeps);
  *tq = n * (bend + stretch);
  *st = n * (dbend + dstretch);
}

static void pads_update(const Kernel *K, const mjModel *m, mjData *d) {
  int every = K->every;
  *K->calls = (*K->calls + 1) % every;
  if (*K->calls != 1 % every) return;
  for (int p = 0; p < K->npads; p++) K->loads[p] = 0.0;
  mjtNum force[6];
  for (int j = 0; j < d->ncon; j++) {
    int g1 = d->contact[j].geom[0], g2 = d->contact[j].geom[1], pad;
    double sign;
    if (g1 == K->floor && K->pad_index[g2] >= 0) { pad = K->pad_index[g2]; sign = 1.0; }
    else if (g2 == K->floor && K->pad_index[g1] >= 0) { pad = K->pad_index[g1]; sign = -1.0; }
    else continue;
    mj_contactForce(m, d, j, force);
    const mjtNum *fr = d->contact[j].frame;
    K->loads[pad] += sign * (force[0] * (fr[0] * K->ax + fr[1] * K->ay + fr[2] * K->az)
                             + force[1] * (fr[3] * K->ax + fr[4] * K->ay + fr[5] * K->az)
                             + force[2] * (fr[6] * K->ax + fr[7] * K->ay + fr[8] * K->az));
  }
  for (int p = 0; p < K->npads; p++)
    m->geom_friction[3 * K->pad_geom[p]] = K->loads[p] > 0.0 ? K->grip : K->slide;
}

/* Up to n steps; stops before a step at which the supply is due (*until <= dt / 2), except the
 * first (the caller has just run it). Returns the steps done. */
int softjump_perstep(const Kernel *K, mjModel *m, mjData *d, int n) {
  int done = 0;
  while (done < n) {
    if (done > 0 && *K->until <= 0.5 * K->dt) break;
    *K->until -= K->dt;
    for (int i = 0; i < K->njnt; i++) {
      double theta = d->qpos[K->qadr[i]];
      K->theta[i] = theta;
      if (K->angle_dependent)
        K->bend[i] = face(K, i, K->felt[2 * i], theta) - face(K, i, K->felt[2 * i + 1], -theta);
    }
    for (int i = 0; i < K->njnt; i++) {
      double tq, st, omega = d->qvel[K->dof[i]];
      d->ctrl[K->ctrl[i]] = K->bend[i];
      torque_and_stiffness(K, i, d->qpos[K->qadr[i]], &tq, &st);
      d->qfrc_applied[K->dof[i]] = -(tq + K->tau_r[i] * st * omega);
    }
    if (K->npads) pads_update(K, m, d);
    mj_step(m, d);
    done++;
  }
  return done;
}

static double curve(const Kernel *K, int i, double theta) {
  int nc = K->n_curve[i];
  const double *a = K->curve_angles + K->curve_off[i], *rate = K->curve_rate + K->curve_off[i];
  const double *vol = K->curve_volume + K->curve_off[i];
  if (theta <= a[0]) return vol[0] + rate[0] * (theta - a[0]);
  if (theta >= a[nc - 1]) return vol[nc - 1] + rate[nc - 1] * (theta - a[nc - 1]);
  int j = bisect_right(a, nc, theta) - 1;
  if (j > nc - 2) j = nc - 2;
  double x = theta - a[j];
  double h = a[j + 1] - a[j];
  return vol[j] + rate[j] * x + 0.5 * (rate[j + 1] - rate[j]) * x * x / h;
}

static double face_volume(const Kernel *K, int i, double theta) {
  double n = (double)K->n_act[i];
  if (K->vol_kind[i] == 0) return n * K->vol_slope[i] * theta;
  return n * curve(K, i, theta);
}

static int supply_step(const Kernel *K, mjData *d, double dt_s) {
  int nf = 2 * K->njnt;
  double volume[64];
  if (nf > 64) return -2;
  for (int i = 0; i < K->njnt; i++) {
    double theta = d->qpos[K->qadr[i]];
    volume[2 * i] = K->base_volume[2 * i] + face_volume(K, i, theta);
    volume[2 * i + 1] = K->base_volume[2 * i + 1] + face_volume(K, i, -theta);
  }
  const double *old = *K->has_volume ? K->volume : volume;
  double tau = K->tau;
  double decay = tau != 0.0 ? exp(-dt_s / tau) : 0.0;
  double p0 = K->p0, flow_max = K->flow_max;
  double min_old = old[0], min_new = volume[0];
  for (int j = 1; j < nf; j++) {
    min_old = old[j] < min_old ? old[j] : min_old;
    min_new = volume[j] < min_new ? volume[j] : min_new;
  }
  if (!(min_old > 0.0 && min_new > 0.0)) return -1;
  for (int j = 0; j < nf; j++) {
    double u = K->command[j], v_old = old[j], v_new = volume[j];
    double p = K->felt[j];
    double target = tau == 0.0 ? u : u + (p - u) * decay;
    if (isinf(flow_max)) { K->felt[j] = target; continue; }
    double limit = flow_max;
    if (K->orifice) {
      double drop = fabs(u - p);
      drop = 1.0 > drop ? 1.0 : drop;
      limit = flow_max * sqrt(drop / K->orifice_drop);
    }
    double held = (p + p0) * v_old / p0;
    double wanted = (target + p0) * v_new / p0;
    double flow = (wanted - held) / dt_s;
    flow = -limit > flow ? -limit : flow;
    flow = limit < flow ? limit : flow;
    K->felt[j] = (held + flow * dt_s) * p0 / v_new - p0;
  }
  for (int j = 0; j < nf; j++) K->volume[j] = volume[j];
  *K->has_volume = 1;
  return 0;
}

static void value_and_slope(const Kernel *K, int i, double p, double theta, double *v, double *s) {
  *v = face(K, i, p, theta);
  *s = 0.0;
  int na = K->n_angles[i];
  if (p <= 0.0 || na == 0) return;
  const double *a = K->angles + K->angles_off[i];
  if (!(a[0] < theta && theta < a[na - 1])) return;
  int j = bisect_right(a, na, theta) - 1;
  if (j < 0) j = 0;
  if (j > na - 2) j = na - 2;
  double span = a[j + 1] - a[j];
  int ng = K->n_grid[i];
  const double *grid = K->grid + K->grid_off[i];
  if (K->has_slopes[i] && p <= grid[ng - 1]) {
    const double *sl = K->slopes + K->slopes_off[i];
    *s = p * (sl[j + 1] - sl[j]) / span;
    return;
  }
  const double *rows = K->rows + K->rows_off[i];
  double lo = interp(grid, rows + j * ng, ng, p);
  double hi = interp(grid, rows + (j + 1) * ng, ng, p);
  *s = (hi - lo) / span;
}

static void hold(const Kernel *K, mjModel *m, mjData *d) {
  for (int i = 0; i < K->njnt; i++) {
    int dof = K->dof[i], adr = K->qadr[i], ctrl = K->ctrl[i];
    double theta = d->qpos[adr] + 0.5 * K->supply_interval * d->qvel[dof];
    double t_pos, s_pos, t_neg, s_neg, torque, stiffness;
    value_and_slope(K, i, K->felt[2 * i], theta, &t_pos, &s_pos);
    value_and_slope(K, i, K->felt[2 * i + 1], -theta, &t_neg, &s_neg);
    double bend = t_pos - t_neg, slope = s_pos + s_neg;
    torque_and_stiffness(K, i, theta, &torque, &stiffness);
    K->bend[i] = bend;
    d->ctrl[ctrl] = bend;
    d->qfrc_applied[dof] = -torque;
    double k0 = K->k0[i], ref0 = K->ref0[i], b0 = K->b0[i];
    double k = stiffness - slope;
    m->jnt_stiffness[K->jnt[i]] = k0 + k;
    m->qpos_spring[adr] = k0 + k != 0.0 ? (k0 * ref0 + k * theta) / (k0 + k) : theta;
    m->dof_damping[dof] = b0 + K->tau_r[i] * stiffness;
  }
}

/* SpineDriver.step's held mode, hook-free, over n steps: the supply step and the hold every
 * supply interval, MuJoCo's mj_step(m, d, k) between. Returns n, or -1 - (steps done) before a
 * supply step with a non-positive gas volume (its state as it was: Python redoes it and raises). */
int softjump_held(const Kernel *K, mjModel *m, mjData *d, int n) {
  int done = 0;
  double dt = K->dt;
  while (done < n) {
    if (*K->until <= 0.5 * dt) {
      if (supply_step(K, d, K->supply_interval) != 0) return -1 - done;
      *K->until += K->supply_interval;
      hold(K, m, d);
    }
    int k = (int)ceil(*K->until / dt - 0.5);
    if (k < 1) k = 1;
    if (k > n - done) k = n - done;
    for (int s = 0; s < k; s++) mj_step(m, d);  /* as the binding's mj_step(m, d, k) */
    *K->until -= k * dt;
    done += k;
  }
  return done;
}

/* SpineDriver.step's per-step mode over n steps, its supply steps included (the same order:
 * the supply when due, then the countdown, the torques, the pads and mj_step). Returns n, or
 * -1 - (steps done) before a supply step with a non-positive gas volume. */
int softjump_perstep_all(const Kernel *K, mjModel *m, mjData *d, int n) {
  int done = 0;
  while (done < n) {
    if (*K->until <= 0.5 * K->dt) {
      if (supply_step(K, d, K->supply_interval) != 0) return -1 - done;
      *K->until += K->supply_interval;
      if (!K->angle_dependent)
        for (int i = 0; i < K->njnt; i++)
          K->bend[i] = face(K, i, K->felt[2 * i], K->theta[i]) - face(K, i, K->felt[2 * i + 1], -K->theta[i]);
    }
    done += softjump_perstep(K, m, d, 1);
  }
  return done;
}
