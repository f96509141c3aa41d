/* Per-step soft-tissue generalised forces: element kinematics, the element laws (disc.c, ligament.c: the one
   implementation of each law) and the mapping to generalised forces, as one pure-array C function.

   Kinematics and mapping have a numpy twin (headneck_cli/forces.py, PassiveForces.reference: same coordinates,
   same order of operations where it matters; both call the same laws). No MuJoCo headers: the caller passes
   pointers to MjData/MjModel arrays (row-major 3x3 matrices, cvel = [angular, linear at subtree_com of the root],
   the sparse tendon Jacobian of MuJoCo 4: ten_J_rownnz/rowadr/colind + data.ten_J).

   Disc (seed section 4, Table 2): translation t of the upper disc frame in the lower one, intrinsic Y-X'-Z''
   Cardan angles (FLX, LB, AR) and their rates -> disc_law -> generalised forces on (t, angles), moment
   M = E^-T tau with E the world Cardan axes (columns y, x', z''). Ligaments: deflection and rate of each tendon
   -> ligament_force (with the failure history) -> tension; muscle tensions come from the caller; all tensions
   are mapped with the sparse tendon Jacobian; in a model compiled without ligament tendons (the impact stepping
   model) the ligaments are site paths instead (paths.c: the same lengths, rates and -J^T t to round-off).
   Free joints: Q_lin = F (world), Q_rot = R^T (M + (p - x_body) x F).
   hn_static_batch: the same disc kinematics and mapping (disc_coordinates, disc_apply) for a batch of body poses
   with frozen element forces, plus site segments, frozen contact forces and the load and gravity: the static
   stiffness's perturbed rows (solve/static.py BatchedForces.stiffness; its numpy twin there).
   Guard: cos(LB) is floored at 1e-12 (LB = +-90 deg is a singular Cardan posture), so finite inputs give finite
   outputs. Build: cc -O2 -shared -fPIC -std=c99 passive.c -lm (done by headneck_cli/native/__init__.py; the
   included law files are part of the build key). */

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "disc.c"
#include "ligament.c"
#include "muscle.c"

typedef struct {
    int nv, nbody, ndisc, ntendon, nlig, ntens;
    int lig_commit;                                  /* 1: each evaluation raises lig_history to the deflections */
    const int *body_rootid, *dof_adr;                /* nbody; dof_adr = first dof of the free joint or -1 */
    const int *ten_rownnz, *ten_rowadr, *ten_colind; /* ntendon, ntendon, nnz */
    const int *disc_upper, *disc_lower;              /* ndisc body ids */
    const double *disc_pos_u, *disc_rot_u;           /* ndisc x 3, ndisc x 9: disc frame in the upper body */
    const double *disc_pos_l, *disc_rot_l;           /* in the lower body */
    const hn_discs *discs;                           /* the disc law's parameters (disc.c) */
    const int *lig_tendon;                           /* nlig tendon ids */
    const hn_ligaments *ligs;                        /* the ligament law's parameters (ligament.c) */
    const double *lig_rest, *lig_damp;               /* nlig: rest length m, damping N s/m */
    double *lig_history;                             /* nlig largest deflections so far (m), or NULL */
    const int *tens_tendon;                          /* ntens: tendons whose tensions the caller gives (muscles) */
    double *tension;                                 /* work, ntendon */
    const struct hn_paths *lig_paths;                /* NULL: ligaments are the tendons lig_tendon; else their site
                                                        paths (paths.c; a model compiled without ligament tendons) */
    double *lig_work;                                /* work with lig_paths: lengths, rates, tensions (nlig each), nv */
} hn_model;

typedef struct {
    const double *xpos, *xmat, *cvel, *subtree_com, *ten_length, *ten_velocity, *ten_J, *xanchor, *xaxis;
} hn_data;

struct hn_paths;
void hn_path_state(const struct hn_paths *P, const hn_model *m, const hn_data *d, double *length, double *velocity);
void hn_path_qfrc(const struct hn_paths *P, const hn_model *m, const hn_data *d, const double *tension,
                  double *qfrc);

int hn_sizeof_model(void) { return (int)sizeof(hn_model); }
int hn_sizeof_data(void) { return (int)sizeof(hn_data); }

static void mat_mul(const double *a, const double *b, double *c) { /* c = a b */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

static void mul_vec(const double *a, const double *v, double *r) { /* r = a v */
    for (int i = 0; i < 3; i++) r[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}

static void mul_tvec(const double *a, const double *v, double *r) { /* r = a^T v */
    for (int i = 0; i < 3; i++) r[i] = a[i] * v[0] + a[3 + i] * v[1] + a[6 + i] * v[2];
}

static void cross3(const double *a, const double *b, double *r) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* add force f (world) at world point p and torque mom (world) on body b */
static void apply_wrench(const hn_model *m, const hn_data *d, int b, const double *f, const double *mom,
                         const double *p, double *qfrc) {
    int a = m->dof_adr[b];
    if (a < 0) return;
    double arm[3], fx[3], tot[3], loc[3];
    for (int i = 0; i < 3; i++) arm[i] = p[i] - d->xpos[3 * b + i];
    cross3(arm, f, fx);
    for (int i = 0; i < 3; i++) tot[i] = mom[i] + fx[i];
    mul_tvec(d->xmat + 9 * b, tot, loc);
    for (int i = 0; i < 3; i++) {
        qfrc[a + i] += f[i];
        qfrc[a + 3 + i] += loc[i];
    }
}

/* velocity of the material point p of body b: w and v (world) */
static void point_velocity(const hn_model *m, const hn_data *d, int b, const double *p, double *w, double *v) {
    const double *cv = d->cvel + 6 * b, *com = d->subtree_com + 3 * m->body_rootid[b];
    double r[3], wr[3];
    for (int i = 0; i < 3; i++) { w[i] = cv[i]; r[i] = p[i] - com[i]; }
    cross3(w, r, wr);
    for (int i = 0; i < 3; i++) v[i] = cv[3 + i] + wr[i];
}

/* Disc n's frame at the poses xpos/xmat (nbody x 3, x 9): lower disc frame rl (world), upper centre pu (world) and
   the coordinates q = (t, Cardan angles a, b, c) of the upper frame in the lower one. */
static void disc_coordinates(const hn_model *m, const double *xpos, const double *xmat, int n, double *rl,
                             double *pu, double *q) {
    int bu = m->disc_upper[n], bl = m->disc_lower[n];
    const double *xu = xmat + 9 * bu, *xl = xmat + 9 * bl;
    double ru[9], rr[9], pl[3], dv[3], tmp[3];
    mat_mul(xl, m->disc_rot_l + 9 * n, rl);
    mat_mul(xu, m->disc_rot_u + 9 * n, ru);
    mul_vec(xl, m->disc_pos_l + 3 * n, tmp);
    for (int i = 0; i < 3; i++) pl[i] = xpos[3 * bl + i] + tmp[i];
    mul_vec(xu, m->disc_pos_u + 3 * n, tmp);
    for (int i = 0; i < 3; i++) { pu[i] = xpos[3 * bu + i] + tmp[i]; dv[i] = pu[i] - pl[i]; }
    mul_tvec(rl, dv, q);
    for (int i = 0; i < 3; i++) /* rr = rl^T ru */
        for (int k = 0; k < 3; k++)
            rr[3 * i + k] = rl[i] * ru[k] + rl[3 + i] * ru[3 + k] + rl[6 + i] * ru[6 + k];
    double s12 = -rr[5];
    if (s12 > 1.0) s12 = 1.0;
    if (s12 < -1.0) s12 = -1.0;
    q[4] = asin(s12);
    q[3] = atan2(rr[2], rr[8]);
    q[5] = atan2(rr[3], rr[4]);
}

/* The generalised forces of disc n's force on (t, angles) gen[6] at its frame (rl, pu, q): force and moment on the
   upper body at pu, their opposites on the lower body. */
static void disc_apply(const hn_model *m, const hn_data *d, int n, const double *rl, const double *pu,
                       const double *q, const double *gen, double *qfrc) {
    double ca = cos(q[3]), sa = sin(q[3]), cb = cos(q[4]), sb = sin(q[4]);
    if (cb < 1e-12) cb = 1e-12; /* guard: Cardan singularity at LB = +-90 deg */
    /* u = local^-T mg in the lower disc frame (local columns: y, x', z''), then world */
    double s = (gen[5] + sb * gen[3]) / cb, u[3], f[3], mom[3], nf[3], nm[3];
    u[0] = ca * gen[4] + sa * s;
    u[1] = gen[3];
    u[2] = -sa * gen[4] + ca * s;
    mul_vec(rl, gen, f);
    mul_vec(rl, u, mom);
    apply_wrench(m, d, m->disc_upper[n], f, mom, pu, qfrc);
    for (int i = 0; i < 3; i++) { nf[i] = -f[i]; nm[i] = -mom[i]; }
    apply_wrench(m, d, m->disc_lower[n], nf, nm, pu, qfrc);
}

static void disc_forces(const hn_model *m, const hn_data *d, int dynamic, int with_rates, double *qfrc) {
    for (int n = 0; n < m->ndisc; n++) {
        int bu = m->disc_upper[n], bl = m->disc_lower[n];
        double rl[9], pu[3], q[6], qd[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, gen[6];
        disc_coordinates(m, d->xpos, d->xmat, n, rl, pu, q);
        if (with_rates) {
            double ca = cos(q[3]), sa = sin(q[3]), cb = cos(q[4]), sb = sin(q[4]);
            if (cb < 1e-12) cb = 1e-12;
            double wl[3], vl[3], wu[3], vu[3], dvel[3], dw[3], wloc[3];
            point_velocity(m, d, bl, pu, wl, vl);
            point_velocity(m, d, bu, pu, wu, vu);
            for (int i = 0; i < 3; i++) { dvel[i] = vu[i] - vl[i]; dw[i] = wu[i] - wl[i]; }
            mul_tvec(rl, dvel, qd);
            mul_tvec(rl, dw, wloc); /* wloc = y ad + x' bd + z'' cd in the lower disc frame */
            qd[4] = ca * wloc[0] - sa * wloc[2];
            qd[5] = (sa * wloc[0] + ca * wloc[2]) / cb;
            qd[3] = wloc[1] + sb * qd[5];
        }
        disc_law(m->discs, n, q, with_rates ? qd : NULL, dynamic, gen, NULL);
        disc_apply(m, d, n, rl, pu, q, gen, qfrc);
    }
}

/* qfrc -= J^T tension over the sparse tendon Jacobian */
static void tendon_qfrc(const hn_model *m, const double *ten_J, const double *tension, double *qfrc) {
    for (int t = 0; t < m->ntendon; t++) {
        double f = tension[t];
        if (f == 0.0) continue;
        int adr = m->ten_rowadr[t], nnz = m->ten_rownnz[t];
        for (int k = 0; k < nnz; k++) qfrc[m->ten_colind[adr + k]] -= ten_J[adr + k] * f;
    }
}

/* Tension of ligament i at deflection dl and rate; with lig_commit, its failure history is then raised to dl (the
   dynamic runs' failure state: this evaluation uses the history so far, later ones include this deflection). */
static double ligament_tension_committed(const hn_model *m, int i, double dl, double rate) {
    double h = m->lig_history ? m->lig_history[i] : -INFINITY;
    double t = ligament_force(m->ligs, i, dl, h, rate, m->lig_damp[i]);
    if (m->lig_commit && m->lig_history && dl > h) m->lig_history[i] = dl;
    return t;
}

/* Generalised forces (nv) of discs, ligaments and (if tension != NULL) the given muscle tensions (ntens), plus
   `external` (nv) if not NULL; qfrc is overwritten. Returns the number of non-finite entries of qfrc. */
int hn_passive(const hn_model *m, const hn_data *d, int dynamic, int with_rates, const double *tension,
               const double *external, double *qfrc) {
    memset(qfrc, 0, sizeof(double) * (size_t)m->nv);
    disc_forces(m, d, dynamic, with_rates, qfrc);
    if (m->lig_paths && m->nlig) { /* ligaments as site paths: the same law on the same lengths and rates */
        double *len = m->lig_work, *rate = len + m->nlig, *ten = rate + m->nlig, *q = ten + m->nlig;
        hn_path_state(m->lig_paths, m, d, len, rate);
        for (int i = 0; i < m->nlig; i++)
            ten[i] = ligament_tension_committed(m, i, len[i] - m->lig_rest[i], with_rates ? rate[i] : 0.0);
        hn_path_qfrc(m->lig_paths, m, d, ten, q);
        for (int i = 0; i < m->nv; i++) qfrc[i] += q[i];
    }
    if (m->ntendon) {
        double *ten = m->tension;
        memset(ten, 0, sizeof(double) * (size_t)m->ntendon);
        for (int i = 0; i < (m->lig_paths ? 0 : m->nlig); i++) {
            int tid = m->lig_tendon[i];
            ten[tid] = ligament_tension_committed(m, i, d->ten_length[tid] - m->lig_rest[i],
                                                  with_rates ? d->ten_velocity[tid] : 0.0);
        }
        if (tension)
            for (int i = 0; i < m->ntens; i++) ten[m->tens_tendon[i]] = tension[i];
        tendon_qfrc(m, d->ten_J, ten, qfrc);
    }
    if (external)
        for (int i = 0; i < m->nv; i++) qfrc[i] += external[i];
    int bad = 0;
    for (int i = 0; i < m->nv; i++) bad += !isfinite(qfrc[i]);
    return bad;
}

/* qfrc (nv, overwritten) = -J^T tension (ntendon, by tendon id) */
void hn_tendon_forces(const hn_model *m, const double *ten_J, const double *tension, double *qfrc) {
    memset(qfrc, 0, sizeof(double) * (size_t)m->nv);
    tendon_qfrc(m, ten_J, tension, qfrc);
}

/* Straight site-to-site segments of the ligaments (then the muscle tendons) for hn_static_batch. */
typedef struct {
    int nseg, nlig;                      /* segments; ligaments (elements 0 .. nlig-1; muscles after them) */
    const int *body_a, *body_b, *elem;   /* start and end site bodies, element of each segment */
    const double *pos_a, *pos_b;         /* the sites in their bodies (nseg x 3) */
} hn_segments;

int hn_sizeof_segments(void) { return (int)sizeof(hn_segments); }

/* Pushing contacts with frozen magnitudes f (BatchedForces.contact_ends): +f n on the sphere's body bs, -f n on
   the other body bo, both through the sphere centre; n moves with the bodies as MuJoCo's collisions define it:
   the centre line of two spheres (ss = 1), or from the closest point of the box (clamped local coordinates) to
   the sphere centre (nloc when the centre is inside the box). Geoms: centre ls / lo in their bodies, box frame rot
   (9) and half sizes in bo. */
typedef struct {
    int n;
    const int *bs, *bo, *ss;
    const double *ls, *lo, *rot, *half, *nloc, *f;
} hn_contacts;

/* Gravity (weight (world, N) at the centre of mass `com` of each listed body) and a world-fixed load (force at
   `point` in body load_body's frame and torque; load_body < 0: none) (BatchedForces.external). */
typedef struct {
    int nw, load_body;
    const int *wbody;
    const double *weight, *com;
    double force[3], torque[3], point[3];
} hn_external;

int hn_sizeof_contacts(void) { return (int)sizeof(hn_contacts); }
int hn_sizeof_external(void) { return (int)sizeof(hn_external); }

static void contact_rows(const hn_model *m, const hn_data *d, const hn_contacts *c, double *qfrc) {
    for (int k = 0; k < c->n; k++) {
        int bs = c->bs[k], bo = c->bo[k];
        const double *ro = d->xmat + 9 * bo;
        double cs[3], po[3], line[3], n[3], f[3], nf[3], zero[3] = {0.0, 0.0, 0.0};
        mul_vec(d->xmat + 9 * bs, c->ls + 3 * k, cs);
        mul_vec(ro, c->lo + 3 * k, po);
        for (int i = 0; i < 3; i++) {
            cs[i] += d->xpos[3 * bs + i];
            line[i] = cs[i] - d->xpos[3 * bo + i] - po[i];
        }
        if (c->ss[k]) {
            double r = sqrt(line[0] * line[0] + line[1] * line[1] + line[2] * line[2]);
            for (int i = 0; i < 3; i++) n[i] = line[i] / r;
        } else {
            const double *rot = c->rot + 9 * k, *half = c->half + 3 * k;
            double tb[3], loc[3], out[3], nl[3], tmp[3];
            mul_tvec(ro, line, tb);
            mul_tvec(rot, tb, loc);
            for (int i = 0; i < 3; i++) {
                double cl = loc[i] < -half[i] ? -half[i] : (loc[i] > half[i] ? half[i] : loc[i]);
                out[i] = loc[i] - cl;
            }
            double dist = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
            for (int i = 0; i < 3; i++) nl[i] = dist > 0.0 ? out[i] / dist : c->nloc[3 * k + i];
            mul_vec(rot, nl, tmp);
            mul_vec(ro, tmp, n);
        }
        for (int i = 0; i < 3; i++) { f[i] = c->f[k] * n[i]; nf[i] = -f[i]; }
        apply_wrench(m, d, bs, f, zero, cs, qfrc);
        apply_wrench(m, d, bo, nf, zero, cs, qfrc);
    }
}

static void external_rows(const hn_model *m, const hn_data *d, const hn_external *e, double *qfrc) {
    double zero[3] = {0.0, 0.0, 0.0}, p[3];
    for (int k = 0; k < e->nw; k++) {
        int b = e->wbody[k];
        mul_vec(d->xmat + 9 * b, e->com + 3 * k, p);
        for (int i = 0; i < 3; i++) p[i] += d->xpos[3 * b + i];
        apply_wrench(m, d, b, e->weight + 3 * k, zero, p, qfrc);
    }
    if (e->load_body >= 0) {
        int b = e->load_body;
        mul_vec(d->xmat + 9 * b, e->point, p);
        for (int i = 0; i < 3; i++) p[i] += d->xpos[3 * b + i];
        apply_wrench(m, d, b, e->force, e->torque, p, qfrc);
    }
}

/* Static stiffness rows (solve/static.py BatchedForces.stiffness): for each of `rows` postures (body poses P
   rows x nbody x 3, R rows x nbody x 9) the disc coordinates disc_q (rows x ndisc x 6), the ligament lengths
   lig_len (rows x nlig, sums of their segments) and the generalised forces qfrc (rows x nv, overwritten) of the
   given, frozen disc forces disc_gen (ndisc x 6, on (t, angles)) and element tensions (nlig + muscles), plus
   (when not NULL) the frozen contact forces and the external load and gravity. */
void hn_static_batch(const hn_model *m, const hn_segments *sg, int rows, const double *P, const double *R,
                     const double *disc_gen, const double *tension, const hn_contacts *con, const hn_external *ext,
                     double *disc_q, double *lig_len, double *qfrc) {
    for (int r = 0; r < rows; r++) {
        hn_data d = {P + 3 * (size_t)m->nbody * r, R + 9 * (size_t)m->nbody * r, 0, 0, 0, 0, 0};
        double *qr = qfrc + (size_t)m->nv * r, *len = lig_len + (size_t)sg->nlig * r;
        memset(qr, 0, sizeof(double) * (size_t)m->nv);
        for (int n = 0; n < m->ndisc; n++) {
            double rl[9], pu[3], *q = disc_q + 6 * ((size_t)m->ndisc * r + n);
            disc_coordinates(m, d.xpos, d.xmat, n, rl, pu, q);
            disc_apply(m, &d, n, rl, pu, q, disc_gen + 6 * n, qr);
        }
        for (int i = 0; i < sg->nlig; i++) len[i] = 0.0;
        for (int k = 0; k < sg->nseg; k++) {
            int a = sg->body_a[k], b = sg->body_b[k], e = sg->elem[k];
            double pa[3], pb[3], v[3], f[3], nf[3], zero[3] = {0.0, 0.0, 0.0};
            mul_vec(d.xmat + 9 * a, sg->pos_a + 3 * k, pa);
            mul_vec(d.xmat + 9 * b, sg->pos_b + 3 * k, pb);
            for (int i = 0; i < 3; i++) {
                pa[i] += d.xpos[3 * a + i];
                pb[i] += d.xpos[3 * b + i];
                v[i] = pb[i] - pa[i];
            }
            double ls = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            if (e < sg->nlig) len[e] += ls;
            double t = tension[e] / ls;
            for (int i = 0; i < 3; i++) { f[i] = t * v[i]; nf[i] = -f[i]; }
            apply_wrench(m, &d, a, f, zero, pa, qr); /* on the start site, towards the end */
            apply_wrench(m, &d, b, nf, zero, pb, qr);
        }
        if (con) contact_rows(m, &d, con, qr);
        if (ext) external_rows(m, &d, ext, qr);
    }
}

#include "paths.c"
#include "stepping.c"
#include "rating.c"
