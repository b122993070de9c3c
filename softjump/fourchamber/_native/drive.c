/* The four-chamber drives' control step in C: the gripper's chamber supplies and finger drives
 * (gripper.GripperDrive.apply) and the crawler's lines, vacuums and superposition
 * (crawler_drive.CrawlerDrive.step). The same operations in the same order as the Python
 * reference (supply.ChamberSupply.step, pneumatics.PneumaticSupply.step, analytic._peel_list
 * and bend_of_checked, finger.hinge_angles_for_bend and solve_2x2, np.interp, np.clip) on IEEE
 * doubles, compiled without FMA contraction: the same numbers (softjump.fourchamber.native). */
#include <math.h>
#include <mujoco/mujoco.h>

#define N_CH 4

typedef struct {
  int n_grid;
  const double *grid, *single, *dual;     /* UnitCurves: pressure -> unit angle */
  const double *sec_single, *sec_dual;    /* FingerMechanics secant K(p) on the same grid */
  double n_units;                         /* the unit count, as Python's int * float uses it */
  const double *dir_cos, *dir_sin;        /* 0-3: chamber 1-4 alone; 4-7: pair (i+1, i+2) */
  double stiffness, max_pressure;
} Curves;

typedef struct {
  double tau, max_rate, half_width; /* pneumatics.SupplyParams; max_rate may be inf */
  double *pressure, *felt;          /* n lines, in and out */
  double *decay_dt, *decay;         /* PneumaticSupply's exp(-dt / tau) of the last dt */
} Line;

typedef struct {
  Curves c;
  int n_fingers, hysteresis, variable_stiffness, n_joints; /* n_joints: hinges per finger */
  double settled_pa, single_w, dual_w;
  Line line;              /* 4 lines per finger, one decay per finger */
  double *felt;           /* ChamberSupply.felt_pressure_pa, 4 per finger */
  int *settled;           /* ChamberSupply.settled_on is not None, per finger */
  double *settled_on;     /* 4 per finger */
  double *last;           /* FingerDrive._last, 4 per finger (NaN: none) */
  const int *act, *jnt;   /* 2 motors, n_joints hinges per finger */
} Gripper;

typedef struct {
  Curves c;
  double max_vacuum;
  Line lines, vacuum;     /* 4 pressure lines, 2 vacuum lines */
  const int *rear_of_line, *bend_act, *suction_act; /* bend_act: front x, y, rear x, y */
} Crawler;

/* np.interp of one x (numpy's arr_interp, compiled_base.c) */
static double np_interp(double x, const double *xp, const double *fp, int n) {
  if (x > xp[n - 1]) return fp[n - 1];
  if (x < xp[0]) return fp[0];
  int lo = 0, hi = n;
  while (lo < hi) {
    int mid = lo + ((hi - lo) >> 1);
    if (x >= xp[mid]) lo = mid + 1; else hi = mid;
  }
  int j = lo - 1;
  if (j == n - 1 || xp[j] == x) return fp[j];
  double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
  double r = slope * (x - xp[j]) + fp[j];
  if (isnan(r)) {
    r = slope * (x - xp[j + 1]) + fp[j + 1];
    if (isnan(r) && fp[j] == fp[j + 1]) r = fp[j];
  }
  return r;
}

static double py_min(double a, double b) { return b < a ? b : a; } /* Python's min(a, b) */
static double np_max(double a, double b) { return a > b ? a : b; } /* numpy: b on ties */
static double np_min(double a, double b) { return a < b ? a : b; }

/* One term of the peel: chambers (first, second) 0-based, second < 0 for a single one. */
typedef struct { int first, second; double pressure; } Term;

/* analytic._peel_list: the decompositions of r (every tie order, or the first only), each
 * handed to `emit` with its terms in order; returns the number of decompositions. */
typedef void (*Emit)(void *ctx, const Term *terms, int n_terms);

static int peel(const double *r, int first_only, Term *prefix, int depth, Emit emit, void *ctx) {
  double shared[N_CH];
  int live[N_CH], n_live = 0;
  for (int i = 0; i < N_CH; i++) {
    shared[i] = py_min(r[i], r[(i + 1) % N_CH]);
    if (shared[i] > 0.0) live[n_live++] = i;
  }
  if (n_live == 0) {
    int n = depth;
    for (int i = 0; i < N_CH; i++)
      if (r[i] > 0) { prefix[n].first = i; prefix[n].second = -1; prefix[n].pressure = r[i]; n++; }
    emit(ctx, prefix, n);
    return 1;
  }
  double weakest = shared[live[0]];
  for (int k = 1; k < n_live; k++)
    if (shared[live[k]] < weakest) weakest = shared[live[k]];
  int branches = 0;
  for (int k = 0; k < n_live; k++) {
    int i = live[k];
    if (!(shared[i] <= weakest * (1.0 + 1e-12))) continue;
    int j = (i + 1) % N_CH;
    double rest[N_CH];
    for (int c = 0; c < N_CH; c++) rest[c] = r[c];
    rest[i] -= weakest;
    rest[j] -= weakest;
    double floor_ = 1e-9 * weakest;
    for (int c = 0; c < N_CH; c++)
      if (rest[c] < floor_) rest[c] = 0.0;
    prefix[depth].first = i;
    prefix[depth].second = j;
    prefix[depth].pressure = weakest;
    branches += peel(rest, first_only, prefix, depth + 1, emit, ctx);
    if (first_only) break;
  }
  return branches;
}

static double angle_of(const Curves *c, const Term *t) {
  return c->n_units * np_interp(t->pressure, c->grid, t->second < 0 ? c->single : c->dual,
                                c->n_grid);
}

typedef struct { const Curves *c; double tx, ty; } BendSum;

static void emit_bend(void *ctx, const Term *terms, int n) {
  BendSum *s = (BendSum *)ctx;
  for (int k = 0; k < n; k++) {
    double angle = angle_of(s->c, &terms[k]);
    int d = terms[k].second < 0 ? terms[k].first : 4 + terms[k].first;
    s->tx += angle * s->c->dir_cos[d];
    s->ty += angle * s->c->dir_sin[d];
  }
}

static double wrap(double a) {
  double w = atan2(sin(a), cos(a));
  return w == -M_PI ? M_PI : w;
}

/* analytic.bend_of_checked: (direction, angle) */
static void bend_of(const Curves *c, const double *p, double *phi, double *theta) {
  Term prefix[2 * N_CH + 2];
  BendSum s = {c, 0.0, 0.0};
  int n = peel(p, 0, prefix, 0, emit_bend, &s);
  s.tx /= (double)n;
  s.ty /= (double)n;
  double angle = hypot(s.tx, s.ty);
  double direction = angle > 1e-12 ? atan2(s.ty, s.tx) : 0.0;
  *phi = wrap(direction);
  *theta = angle;
}

typedef struct { const Curves *c; double k, w; } SecantSum;

static void emit_secant(void *ctx, const Term *terms, int n) {
  SecantSum *s = (SecantSum *)ctx;
  for (int t = 0; t < n; t++) {
    double weight = angle_of(s->c, &terms[t]);
    const double *table = terms[t].second < 0 ? s->c->sec_single : s->c->sec_dual;
    s->k += weight * np_interp(terms[t].pressure, s->c->grid, table, s->c->n_grid);
    s->w += weight;
  }
}

/* FingerMechanics.secant_stiffness_nm_per_rad */
static double secant(const Curves *c, const double *p) {
  Term prefix[2 * N_CH + 2];
  SecantSum s = {c, 0.0, 0.0};
  peel(p, 1, prefix, 0, emit_secant, &s);
  return s.w > 0.0 ? s.k / s.w : c->sec_dual[0];
}

/* finger.tip_axis: its first two components */
static void tip_axis(double a, double b, double n_units, double *ax, double *ay) {
  double ca = cos(a / 2), sa = sin(a / 2), cb = cos(b / 2), sb = sin(b / 2);
  double w = ca * cb, x = sa * cb, y = ca * sb, z = sa * sb;
  double norm_v = sqrt(x * x + y * y + z * z);
  if (norm_v < 1e-15) { *ax = 0.0; *ay = 0.0; return; }
  double half = n_units * atan2(norm_v, w);
  double s = sin(half) / norm_v;
  w = cos(half), x = x * s, y = y * s, z = z * s;
  *ax = 2 * (x * z + w * y);
  *ay = 2 * (y * z - w * x);
}

/* finger.hinge_angles_for_bend */
static void hinge_angles(double phi, double theta, double n_units, double *q) {
  double tx = sin(theta) * cos(phi), ty = sin(theta) * sin(phi);
  double u = theta / n_units;
  q[0] = u * -sin(phi);
  q[1] = u * cos(phi);
  if (theta == 0.0) return;
  int have_jac = 0;
  double j00 = 0, j01 = 0, j10 = 0, j11 = 0;
  for (int it = 0; it < 8; it++) {
    double ax, ay;
    tip_axis(q[0], q[1], n_units, &ax, &ay);
    double r0 = ax - tx, r1 = ay - ty;
    if (np_max(fabs(r0), fabs(r1)) < 1e-10) break;
    if (!have_jac) {
      const double eps = 1e-7;
      double x0, y0, x1, y1;
      tip_axis(q[0] + eps * 1.0, q[1] + eps * 0.0, n_units, &x0, &y0);
      tip_axis(q[0] + eps * 0.0, q[1] + eps * 1.0, n_units, &x1, &y1);
      j00 = (x0 - ax) / eps, j10 = (y0 - ay) / eps;
      j01 = (x1 - ax) / eps, j11 = (y1 - ay) / eps;
      have_jac = 1;
    }
    /* solve_2x2 */
    double a00 = j00, a01 = j01, a10 = j10, a11 = j11, b0 = r0, b1 = r1;
    if (fabs(a10) > fabs(a00)) {
      a00 = j10, a01 = j11, a10 = j00, a11 = j01, b0 = r1, b1 = r0;
    }
    double low = a10 * (1.0 / a00);
    double x1 = (b1 - low * b0) / (a11 - low * a01);
    double x0 = (b0 - a01 * x1) / a00;
    q[0] = q[0] - x0;
    q[1] = q[1] - x1;
  }
}

/* pneumatics.PneumaticSupply.step of lines [first, first + n) with the decay slot `slot` */
static void line_step(const Line *L, int first, int n, int slot, const double *command,
                      double dt) {
  double *p = L->pressure + first, *felt = L->felt + first;
  for (int k = 0; k < n; k++) {
    double rate;
    if (L->tau == 0.0) {
      rate = (command[k] - p[k]) / dt;
    } else {
      if (dt != L->decay_dt[slot]) {
        L->decay_dt[slot] = dt;
        L->decay[slot] = exp(-dt / L->tau);
      }
      double target = command[k] + (p[k] - command[k]) * L->decay[slot];
      rate = (target - p[k]) / dt;
    }
    if (!isinf(L->max_rate)) rate = np_min(np_max(rate, -L->max_rate), L->max_rate);
    p[k] = p[k] + rate * dt;
    felt[k] = L->half_width == 0.0
                  ? p[k]
                  : np_min(np_max(felt[k], p[k] - L->half_width), p[k] + L->half_width);
  }
}

static int pressures_ok(const double *p, int n, double max) {
  for (int k = 0; k < n; k++)
    if (!(isfinite(p[k]) && p[k] >= 0.0 && p[k] <= max)) return 0;
  return 1;
}

typedef struct { double share[N_CH]; } Share;

static void emit_share(void *ctx, const Term *terms, int n) {
  Share *s = (Share *)ctx;
  for (int t = 0; t < n; t++)
    if (terms[t].second >= 0) {
      s->share[terms[t].first] += terms[t].pressure;
      s->share[terms[t].second] += terms[t].pressure;
    }
}

/* supply.ChamberSupply.step of finger f; the felt pressures are left in G->felt */
static void chamber_step(const Gripper *G, int f, const double *command, double dt) {
  double *felt = G->felt + 4 * f, *on = G->settled_on + 4 * f;
  if (G->settled[f]) {
    int same = 1;
    for (int k = 0; k < N_CH; k++) same &= command[k] == on[k];
    if (same) return;
  }
  G->settled[f] = 0;
  line_step(&G->line, 4 * f, N_CH, f, command, dt);
  double line[N_CH], dev = 0.0;
  for (int k = 0; k < N_CH; k++) {
    line[k] = G->line.felt[4 * f + k];
    double e = fabs(line[k] - command[k]);
    dev = k == 0 ? e : np_max(dev, e);
  }
  if (dev <= G->settled_pa) {
    for (int k = 0; k < N_CH; k++) {
      G->line.pressure[4 * f + k] = line[k] = command[k];
      on[k] = command[k];
    }
    G->settled[f] = 1;
  }
  if (!G->hysteresis) {
    for (int k = 0; k < N_CH; k++) felt[k] = line[k];
    return;
  }
  /* half_widths_pa: the dual share of each chamber from the first peel of the clipped lines */
  double clipped[N_CH];
  for (int k = 0; k < N_CH; k++) clipped[k] = np_min(np_max(line[k], 0.0), G->c.max_pressure);
  Term prefix[2 * N_CH + 2];
  Share s = {{0.0, 0.0, 0.0, 0.0}};
  peel(clipped, 1, prefix, 0, emit_share, &s);
  for (int k = 0; k < N_CH; k++) {
    double share = line[k] > 0 ? s.share[k] / line[k] : 0.0;
    double width = G->single_w + np_min(np_max(share, 0.0), 1.0) * (G->dual_w - G->single_w);
    double v = np_min(np_max(felt[k], line[k] - width), line[k] + width);
    felt[k] = np_max(v, 0.0);
  }
}

/* gripper.GripperDrive.apply past its settled check: every finger's supply step, then its
 * FingerDrive.apply; -1 (nothing changed) if a command is not in [0, max] Pa. */
int softjump_gripper_apply(Gripper *G, mjModel *m, mjData *d, const double *command, double dt) {
  if (!pressures_ok(command, 4 * G->n_fingers, G->c.max_pressure)) return -1;
  for (int f = 0; f < G->n_fingers; f++) {
    chamber_step(G, f, command + 4 * f, dt);
    const double *felt = G->felt + 4 * f;
    double *last = G->last + 4 * f;
    int same = 1;
    for (int k = 0; k < N_CH; k++) same &= felt[k] == last[k];
    if (same) continue;
    for (int k = 0; k < N_CH; k++) last[k] = felt[k];
    double phi, theta, q[2];
    bend_of(&G->c, last, &phi, &theta);
    hinge_angles(phi, theta, G->c.n_units, q);
    double k = G->c.stiffness;
    if (G->variable_stiffness) {
      k = secant(&G->c, last);
      for (int j = 0; j < G->n_joints; j++) m->jnt_stiffness[G->jnt[G->n_joints * f + j]] = k;
    }
    d->ctrl[G->act[2 * f]] = k * q[0];
    d->ctrl[G->act[2 * f + 1]] = k * q[1];
  }
  return 0;
}

/* crawler_drive.CrawlerDrive.step: -1 (nothing changed) if an action is out of range. */
int softjump_crawler_step(Crawler *C, mjModel *m, mjData *d, const double *action, double dt) {
  (void)m;
  if (!pressures_ok(action, 4, C->c.max_pressure) || !pressures_ok(action + 4, 2, C->max_vacuum))
    return -1;
  line_step(&C->lines, 0, 4, 0, action, dt);
  line_step(&C->vacuum, 0, 2, 0, action + 4, dt);
  double side[2][N_CH], ctrl[4];
  for (int k = 0; k < N_CH; k++) {
    side[0][k] = C->lines.felt[k];
    side[1][C->rear_of_line[k]] = C->lines.felt[k];
  }
  for (int s = 0; s < 2; s++) {
    for (int k = 0; k < N_CH; k++) side[s][k] = np_min(side[s][k], C->c.max_pressure);
    if (!pressures_ok(side[s], N_CH, C->c.max_pressure)) return -2;
    double phi, theta, q[2];
    bend_of(&C->c, side[s], &phi, &theta);
    hinge_angles(phi, theta, C->c.n_units, q);
    ctrl[2 * s] = C->c.stiffness * q[0];
    ctrl[2 * s + 1] = C->c.stiffness * q[1];
  }
  for (int k = 0; k < 4; k++) d->ctrl[C->bend_act[k]] = ctrl[k];
  d->ctrl[C->suction_act[0]] = C->vacuum.felt[0];
  d->ctrl[C->suction_act[1]] = C->vacuum.felt[1];
  return 0;
}
