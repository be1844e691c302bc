/*
 * yl_table.h — the grid behind the "young-laplace-table" model (yl_table.c),
 * shared by the model, its generator (tools/gen_yl_table.c) and its test.
 * Internal: not part of the public API (pendular.h).
 *
 * The table holds, on a regular grid over five normalised coordinates (the
 * domain; the grid has one node more below r = 0.1 and above YLT_THETA_MAX,
 * where the second differences of the domain's end nodes need one),
 *   x0 = log10 r                         r in [0.1, 1]
 *   x1 = theta_a, x2 = theta_b (degrees) in [0, YLT_THETA_MAX]
 *   x3 = u = (V* / r^3)^(1/8)            V* / r^3 in [1e-8, 0.56^4 = 0.0983]
 *        (the correction changes about as fast per decade of V* over the
 *        whole range: linear in u is within a factor two of linear in log V*)
 *   x4 = asinh(d / l) / asinh(D_Lian / l)  in [0, 1], l = sqrt(V* / (pi R_h))
 *        the thin-gap length (R_h = 2r / (1 + r)): near contact the force
 *        changes on the scale l, which is much less than D_Lian for small V*
 * the correction c = F_young-laplace / F_A and its second differences along
 * x0..x3, and on the first four the young-laplace stability limit as
 * q = D_YL / D_Lian.  F_A is the toroidal bridge's force taken at the
 * contact line on sphere A (y_A (kappa y_A + sin beta_A), the toroidal
 * model's force sin(psi) / neck_radius times its own): the toroidal force
 * itself is taken at the gorge clamped to the bridge, which has a kink where
 * the gorge reaches a contact line (large angles and volumes), and the
 * kink, not the exact meniscus, limited every interpolation of
 * F_YL / F_toroidal there (cubic no better than linear, measured).  F_A is
 * smooth, and so is c.
 *
 * Lian's distance (closed form) scales the separation: the young-laplace
 * limit D_YL, 0.4 to 1.0 D_Lian here, is no smooth coordinate (it has a cusp
 * where the limit turns from a fold into the symmetry-breaking branch point,
 * e.g. along theta_a = theta_b at r = 1), and it costs a walk along the
 * bridge family.  Near D_YL the force falls like sqrt(D_YL - d), which no
 * polynomial follows, so nodes beyond YLT_CUT D_YL are left without a value:
 * a case is inside the table only where its whole stencil is below that cut.
 *
 * Interpolation (ylt_eval): along x4 the Lagrange cubic through the 4
 * nearest nodes; along x0..x3 the cubic spline formula of each cell from
 * its 2 end nodes and their second differences D_k (stored), without the
 * mixed terms (D_kj, of 4th order):
 *   f = sum over the 16 corners of prod_k a_k c + sum_k b_k prod_{j!=k} a_j D_k,
 *   a = 1 - t, b = -t (1 - t)(2 - t) / 6 at the lower node,
 *   a = t,     b = -t (1 - t)(1 + t) / 6 at the upper node,
 * cubic accuracy along every axis from 2 nodes per axis (16 lines of
 * nodes, each read contiguously) instead of 4 (256 lines).
 *
 * The data file (lib/yl_table.bin, embedded into libpendular as a C array at
 * build time) is: the YLT_HEADER-byte header of ylt_header(), then q on the
 * 4-D grid, then on the 5-D grid the YLT_NV values (c, D_0, D_1, D_2, D_3)
 * of each node; each value an IEEE-754 binary32 in little-endian byte
 * order, the last index (s, resp. u) varying fastest after the value index.
 * A value c = 0 marks a node where a solve failed (or beyond the cut); a
 * case whose stencil touches one is outside the table's domain.  D_k at a
 * node is c[i-1] - 2 c[i] + c[i+1] along axis k, else (an end of the axis, or
 * a neighbour without a value) extrapolated linearly from the two below
 * (2 D[i-1] - D[i-2]), else from the two above, else copied from the one
 * below or above, else 0 (ylt_second_differences).
 */
#ifndef PENDULAR_YL_TABLE_H
#define PENDULAR_YL_TABLE_H

#include <stddef.h>

#include "pendular.h"

#ifndef YLT_NR /* (the node counts can be set at build time for studies of the grid) */
#define YLT_NR 8
#define YLT_NA 14
#define YLT_NB 14
#define YLT_NW 13
#define YLT_NS 34
#endif
#define YLT_NV 5 /* values per node: c and its second differences along x0..x3 */
#define YLT_THETA_MAX 80.0
#define YLT_CUT 0.85
#define YLT_JUMP 0.25 /* ylt_drop_jumps */
#define YLT_CUBIC 0x1fu /* ylt_eval's mode of the model: cubic along every axis */
#define YLT_HEADER 108
#define YLT_NQ ((size_t)YLT_NR * YLT_NA * YLT_NB * YLT_NW)
#define YLT_NC (YLT_NQ * YLT_NS)
#define YLT_BYTES (YLT_HEADER + 4 * (YLT_NQ + YLT_NV * YLT_NC))

/* ylt_axis_lo/hi: the ends of axis k (0..4) in its coordinate above;
 * ylt_axis_n: its node count. */
double ylt_axis_lo(int k);
double ylt_axis_hi(int k);
int ylt_axis_n(int k);

/* ylt_header: write the YLT_HEADER bytes that start the data file (magic,
 * node counts and axis ends), so that a file made for another grid is
 * refused. */
void ylt_header(unsigned char *h);

/* ylt_line: compute the table's values on the line of nodes (ir, ia, ib,
 * iw): *q (0 if the young-laplace limit failed) and c[0..YLT_NS-1] (0 where a
 * solve failed or beyond the cut), exactly as the generator stores them
 * (binary32); nodes whose value jumps are dropped (ylt_drop_jumps). */
void ylt_line(int ir, int ia, int ib, int iw, float *q, float *c);

/* ylt_drop_jumps: in the line c of YLT_NS values (0: none), set to 0 each
 * value off by more than YLT_JUMP (relative) from what its neighbours
 * predict (their mean, else the linear extrapolation from one side): a
 * young-laplace solve that fell on another bridge (seen: 6x too small a
 * force, at the largest volumes near the cut, between two right ones).
 * Along a line c changes by at most a few per cent a node. */
void ylt_drop_jumps(float *c);

/* ylt_second_differences: from c on the whole 5-D grid (YLT_NC values, s
 * fastest), the second differences d[k][node] along axis k = 0..3 as the
 * data file stores them (rule above; binary32 arithmetic in double, rounded
 * once). */
void ylt_second_differences(const float *c, float *const d[4]);

/* ylt_eval: the tabulated correction *c = F_YL / F_A for nc, interpolated
 * (above) with the second differences along axis k < 4 where bit k of mode
 * is set (else linearly) and cubically along x4 where bit 4 is (else
 * linearly); the model uses YLT_CUBIC, all five.  PENDULAR_ENOTSUP naming
 * the input when nc is outside the table's domain. */
pendular_status ylt_eval(const pendular_ncase *nc, unsigned mode, double *c,
                         pendular_error *err);

/* ylt_force_a: the toroidal force at the contact line on sphere A, F_A =
 * sin(psi) F / neck_radius, of the toroidal result t (> 0 for the bridges
 * of the table's domain; 0 when t has no positive one). */
double ylt_force_a(const pendular_nresult *t);

/* ylt_limit_of: the tabulated young-laplace stability limit D_YL of nc
 * (multilinear in q; its separation is ignored), or PENDULAR_ENOTSUP naming
 * the input outside the table's box. */
pendular_status ylt_limit_of(const pendular_ncase *nc, double *D, pendular_error *err);

/* ylt_data: the embedded data file (YLT_BYTES bytes) and its length. */
const unsigned char *ylt_data(size_t *len);

#endif
