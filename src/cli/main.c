/* src/cli/main.c -- `vesflow <command> [options]`: the command table and
 * the dispatcher.  To add a command: one entry below + one file
 * src/cli/cmd_<name>.c (declare its function in cli.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "vesflow/version.h"

static const cli_command commands[] = {
    {"shape", "the fixed-V* shape family as a table: axes, bending energy, "
              "Keller-Skalak factors",
     "--vstar V [--f3 deviatoric|full] [--points N] [--eta-in X] "
     "[--eta-mb Y] [-o FILE]",
     "Output: TSV, one row per point of the regular coordinate\n"
     "s = sqrt(alpha_max - alpha_D) (cell midpoints, so neither singular end\n"
     "is sampled: dF/dalpha_D is infinite at alpha_max, B at alpha_D = 0).\n"
     "Columns: alpha_D, a1 a2 a3 (a1 = 1), F_8pi = F/(8 pi kappa), dF_dalpha\n"
     "and P_dF_dalpha (kappa; P = 1 - (alpha_D/alpha_max)^2), f0 f1 f2 f3 and B\n"
     "(Keller-Skalak, docs/model.md section 4, at --eta-in/--eta-mb), s.  The header\n"
     "gives alpha_max, p_min, the prolate member and F at both ends.\n",
     cli_cmd_shape},
    {"redcell", "fixed red-cell-like ellipsoids in shear: the Keller-Skalak arc, thresholds, "
                "Table 1 and the Tran-Son-Tay overlays",
     "[--table ks-arc|ks-table1|tst-young|tst-old] [--arc-vstar V] [--volume U] [--points N] "
     "[--eta-mb Y] [--f3 R] [--eta-out-cp X] [--eta-in-cp X] [--data DIR] [-o FILE]",
     "Fixed ellipsoids a1 >= a3 >= a2 (a1 a2 in the shear plane, a3 along the\n"
     "vorticity) in the Keller-Skalak theory (vesflow/redcell.h).  ks-arc: the\n"
     "arc of V*(1, p, q) = V* from the a3 = a1 member (upper root) through the\n"
     "fold to the prolate a2 = a3, axes in um at --volume, with the threshold\n"
     "eta_in_c (B = 1) and the rigid flipping period K T.  ks-table1: Keller &\n"
     "Skalak's Table 1 rows (data/) beside the arc's members and both\n"
     "thresholds.  tst-young, tst-old: the measured tank-treading frequency\n"
     "and angle (Tran-Son-Tay et al. 1984, data/) beside the fixed-shape model\n"
     "at the measured axes, with and without membrane viscosity, and the eta_m\n"
     "that reproduces the measured frequency.\n",
     cli_cmd_redcell},
    {"run", "integrate one trajectory (t, alpha_D, theta, resets) of the "
            "two-variable model",
     "--vstar V [--eta-in X] [--eta-mb Y] --shear G [--t-end T] [--dt H] "
     "[--method adaptive|rk4|heun] [--rtol R] [--atol A] [--h-max H] [--kT K] [--seed S] "
     "[--alpha0 A] [--theta0 T0] [--output-every DT] [--max-steps N] "
     "[--f3 deviatoric|full] [-o FILE]",
     "Output: TSV with columns t (in tau = eta0 R_S^3/kappa), alpha_D, theta\n"
     "(radians, unwrapped: tumbling decreases without bound, swinging stays\n"
     "bounded) and resets (how often alpha_D reached 0 and (alpha_D, theta)\n"
     "was reset to (0, pi/4 mod pi), docs/model.md section 5), every\n"
     "--output-every from t = 0 to --t-end.  Default start: the prolate rest\n"
     "shape of this V* at theta = pi/4.  --kT > 0 adds thermal noise and\n"
     "needs --method heun; the same --seed gives the same table.  The default\n"
     "method is adaptive: fixed-step rk4 can cross alpha_D = 0 spuriously\n"
     "near a close approach (B ~ 1/alpha_D), see results/README.md.\n",
     cli_cmd_run},
    {"fig1b", "the three trajectories of the paper's Fig. 1b and their plot",
     "[--outdir DIR] [--strain-end X] [--strain-every DX] [--dt H] "
     "[--method adaptive|rk4] [--model M] [--friction R] [--alpha-fixed A]",
     "Writes DIR/fig1b_shear1.8.tsv, fig1b_shear3.tsv, fig1b_shear10.tsv\n"
     "(each byte-identical to the `vesflow run` recorded in its header:\n"
     "V* 0.78, eta_in* 1, eta_mb* 2.9, no noise, default start) and\n"
     "DIR/fig1b.png (theta/pi against the strain gamma_dot* t) with its\n"
     "gnuplot script DIR/fig1b.gp.  Needs gnuplot.\n",
     cli_cmd_fig1b},
    {"fixed-points", "all tank-treading fixed points with eigenvalues and type",
     "--vstar V [--eta-in X] [--eta-mb Y] --shear G [--f3 deviatoric|full] [-o FILE]",
     "Output: TSV, one row per fixed point (sorted by alpha_D): alpha_D, theta\n"
     "(radians, (-pi/2, pi/2]), s = sqrt(alpha_max - alpha_D), trace and det of\n"
     "the Jacobian, eigenvalues ev1 (larger real part) and ev2, stable (0/1),\n"
     "type (a word: stable_node, unstable_node, stable_focus, unstable_focus,\n"
     "saddle, nonhyperbolic), B and the residual max|dy/dt|.\n",
     cli_cmd_fixed_points},
    {"continue", "equilibrium branches in one parameter with folds and Hopf points (l1)",
     "--vstar V --vary shear|eta-in|eta-mb --from A --to B [--eta-in X] [--eta-mb Y] "
     "[--shear G] [--f3 R] [--log] [--max-points N] [--step-max H] [-o FILE] "
     "[--special FILE]",
     "Starts from every fixed point at --from and at --to and continues each\n"
     "(pseudo-arclength in (s, theta, parameter), vesflow/continue.h) until it\n"
     "ends on from or to (a branch through fixed points at both ends is traced\n"
     "once), or at an end of the shape family; s >= 0 on every branch.\n"
     "Branch table (-o): branch, point, the parameter, alpha_D, theta, s,\n"
     "n_unstable, trace, det, type (a word, as fixed-points), label (a word:\n"
     "- regular, LP fold, BP branch point, HB Hopf, EP start/end).  Special\n"
     "points (--special): branch, point, label, status, parameter, alpha_D,\n"
     "theta, s, omega, coef (LP: fold coefficient a; HB: first Lyapunov\n"
     "coefficient l1), eigenvalues.  A branch that fails is reported with its\n"
     "reason and last good point (exit 1); the rows computed are kept.\n",
     cli_cmd_continue},
    {"boundary", "fold and Hopf curves bounding the tank-treading region, with BT, cusp, GH points",
     "--vstar V [--plane eta-in:shear|eta-mb:shear] [--shear-range A:B] [--visc-range A:B] [--eta-mb Y | --eta-in X] [--f3 R] [--outside] [-o PREFIX]",
     "Two-parameter continuation (vesflow/boundary.h) of the fold (det J = 0)\nand Hopf (tr J = 0) curves of the fixed points in the plane, in\n(s, theta, viscosity, ln shear), seeded on several shear lines from the\nfixed points in closed form (sin 2theta = c F'/shear, then B = 1/cos 2theta\nsolved for the viscosity).  PREFIX_curves.tsv: one row per curve point\n(curve, kind, segment label, boundary / bistable-edge flags, viscosity,\nshear, alpha_D, theta, eigenvalues, l1, a, outside attractor).\nPREFIX_special.tsv: BT, cusp, GH, crossings (with boundary-switch flag),\nTS (--outside: tumbling -> swinging beyond the saddle-node) and curve\nends.  A curve that fails is reported with its reason and last good point\n(exit 1), rows kept.\n",
     cli_cmd_boundary},
    {"sweep", "map of attractors (tank-treading, tumbling, swinging) over a viscosity x shear grid",
     "--vstar V --x eta-in|eta-mb --x-range A:B:N [--y shear] --y-range A:B:N [--log-y] [--threads N] [--eta-in X | --eta-mb Y] [--ics N] [--max-steps N] [--f3 R] [-o FILE]",
     "Each cell is classified by direct integration until Poincare returns\nconverge (vesflow/classify.h), from --ics initial conditions (default 4)\nfor coexistence.  Columns: x (the swept viscosity), shear, state (a word:\nundecided, tank-treading, tumbling, swinging-reset, swinging-smooth),\nstate_code (its number 0..4, in that order), branch (tank-treading: +1 theta* > 0, -1 theta* < 0),\nalpha_min alpha_max theta_min theta_max over one period, period, frequency,\nf_tumble (half-turns of theta per tau), rotations, resets_per_period,\nn_attractors, bistable, n_undecided, primary_ic, status.  Rows are x outer,\nshear inner; the table is identical for any --threads.  Progress (cells\ndone) is shown on stderr only when it is a terminal.\n",
     cli_cmd_sweep},
    {"phase-diagram", "the dynamic phase diagram (paper Fig. 4): tank-treading boundaries and tumbling-to-swinging lines for several V*",
     "[--vstar V1,V2,...] [--plane eta-in:shear|eta-mb:shear] [--eta-mb Y | --eta-in X] [--visc-range A:B] [--shear-range A:B] [--n-visc N] [--scan-shear N] [--refine R] [--threads N] [--model M] [--friction R] [-o PREFIX]",
     "One table PREFIX.tsv and one plot PREFIX.png (+ PREFIX.gp), laid out like\nthe paper's Fig. 4: viscosity across, gamma_dot* up (log).  line 1 (dashed):\nthe tank-treading boundary, the fold/Hopf curve segments of `vesflow\nboundary` that bound the tank-treading region; line 2 (solid): the\ntumbling-to-swinging line, by bisection in shear at fixed viscosity\n(vf_tsline) and in viscosity at fixed shear, each to 1e-4 relative and\nchecked under 100x tighter integration tolerances.  One colour per V*.\nDefaults: V* 0.78,0.85,0.9, eta-in plane at eta_mb* = 0, eta_in* 1..10\n(eta-mb plane: eta_in* = 1, eta_mb* 0..10), gamma_dot* 0.1..100.\n"
     "--model L: lines 1 and 4 on level L (qs-harmonic: its closed-form limit);\n"
     "the tumbling-to-swinging lines are the ellipsoid's only (the header says\n"
     "why; --bisection and --alpha-reset refused on the other levels).\n",
     cli_cmd_phase_diagram},
    {"paper", "regenerate every figure of the paper (Figs 1b, 2, 3 + inset, 4a, 4b) as TSV + PNG",
     "[-o DIR] [--threads N] [--reset-rule nearest|paper] [--quick] [--only LIST] [--model M]",
     "Writes into DIR (default results): fig1b_* (as `vesflow fig1b`),\nfig2_etamb2.9.tsv, fig2_etamb4.1.tsv, fig2.png (f_tum/f_KS: exact flow,\nRK4 with the reset rule, noise ensembles with standard errors and seeds),\nfig3.tsv/png (amplitudes at V* 0.9, eta_in* 6, eta_mb* 0), fig3_inset.*\n(F(alpha_D)), fig4a.* and fig4b.* (as `vesflow phase-diagram` in the\neta-mb and eta-in planes), ks_points.tsv (the Kantsler-Steinberg points).\nEvery .png has its gnuplot script .gp.  --quick: low resolution, for tests.\n"
     "--model L: the figures defined on level L (docs/model_levels.md), the\n"
     "others skipped with one line on stderr (named in --only: exit 2):\n"
     "ellipsoid all; qs-cubic fig1b, fig3-inset (F on the constraint circle),\n"
     "fig4b, ks-points (fig4a with --friction qs-mb); qs-harmonic fig1b, fig4b\n"
     "(its closed-form limit; fig4a with --friction qs-mb); fixed-shape fig1b,\n"
     "fig4a, fig4b, ks-points.  Fig. 2 and 3 are the ellipsoid's only.\n",
     cli_cmd_paper},
    {"tsline", "the tumbling-to-swinging line of the exact flow, continued as a connection at alpha_D = 0",
     "--vstar V [--plane eta-in:shear|eta-mb:shear] [--shear-range A:B] [--visc-range A:B] [--eta-mb Y | --eta-in X] [--f3 R] [--alpha-reset A] [-o FILE]",
     "The line where the orbit leaving alpha_D = 0 (theta = pi/4) returns to it\nexactly along the incoming separatrix (theta = -pi/4) (vesflow/tsconnect.h),\nseeded by a scan from the box's right edge and traced by pseudo-arclength\nin (viscosity, ln shear) in both directions, to the box edge and to where\nthe connection ends at the tank-treading boundary.  No reset level enters;\n--alpha-reset A > 0 traces instead the reading of a classifier that resets\nevery orbit reaching alpha_D = A upward.  Columns: half, point, visc,\nshear, dvisc, dlnshear (unit tangent), turning.  A failure is reported with\nits reason and last good point (exit 1), rows kept.\n",
     cli_cmd_tsline},
    {"compare", "the tank-treading boundaries of the model levels (ellipsoid, qs-harmonic, qs-cubic, fixed-shape) in one table and plot",
     "--vstar V [--plane eta-in:shear|eta-mb:shear] [--eta-mb Y | --eta-in X] [--shear-range A:B] [--visc-range A:B] [--f3 R] [--friction R] [-o PREFIX]",
     "The fold and Hopf curves and codimension-two points of `boundary` for each\nmodel level of docs/model_levels.md, in one table (column model) and, with\n-o PREFIX, PREFIX.tsv and the plot PREFIX.png (boundary segments, BT/CP/GH\npoints).  A level whose boundary has no curve in the box (qs-harmonic: its\ntank-treading points lie on the circle's end; any qs level in the eta-mb\nplane with --friction ks, where eta_mb does not enter) has no rows.\n",
     cli_cmd_compare},
    {"cycles", "swinging and tumbling cycles continued in one parameter: period, Floquet multiplier, amplitudes, end at the tumbling-to-swinging connection",
     "--vstar V --vary shear|eta-in|eta-mb --from A --to B [--kind swinging|tumbling] [--eta-in X] [--eta-mb Y] [--shear G] [--f3 R] [--model M] [--alpha-end A] [--max-points N] [-o FILE] [--special FILE]",
     "Periodic orbits of the model continued by collocation (vesflow/cycles.h).\n"
     "swinging (default): closed cycles born at every Hopf point of the\n"
     "tank-treading branches in [from, to] (none there: from the integrated\n"
     "swinging orbit, as tumbling); tumbling: the rotating cycle (theta\n"
     "decreases by pi per period) integrated at --from and continued towards\n"
     "--to (or at --to, back).  The cycles are continued in the regular chart\n"
     "ln(s_max - s) with time dtau = dt/alpha_D, in which alpha_D = 0 (singular\n"
     "in t) is approached smoothly; a branch stops where min alpha_D falls to\n"
     "--alpha-end times alpha_max (label TS), with the connection parameter\n"
     "extrapolated and the tumbling-to-swinging connection located there\n"
     "(vesflow/tsconnect.h).  --model other than the ellipsoid (or --friction\n"
     "qs-mb): the s chart, --alpha-end >= 1e-4.\n"
     "Branch table (-o): branch, point, the parameter, period (tau units),\n"
     "multiplier, alpha_min, alpha_max, theta_min, theta_max, amplitude,\n"
     "winding, stable, label.  Special points (--special): branch, point,\n"
     "label (HB, EP, LPC, PD, NS, TS), parameter, period, multiplier,\n"
     "alpha_min, l1, omega, p_star, shear_conn.  A branch that fails is\n"
     "reported with its reason and last good point (exit 1), rows kept.\n",
     cli_cmd_cycles},
    {"plot", "draw any table vesflow writes (branches, boundaries, sweeps, phase diagrams, runs) as a PNG",
     "FILE.tsv [-o FILE.png]",
     "Reads the table's header (the '# vesflow <version> <command>' line and\n'# columns:', or the engine's '# cont-branch 2', '# cont-special 2',\n'# cont-curve2 2', '# cont-special2 2', '# cont-po-branch 2' format lines\nand '# columns:') to decide what it is,\nand draws it through gnuplot: continue branches solid where stable and\ndashed where unstable, special points (LP, HB, BP) labelled; boundary\ncurves (solid where they bound tank-treading) with the special points of\nthe PREFIX_special.tsv beside them (BT, CP, GH, X, TS); sweep maps as one\ncoloured cell per state, bistable cells marked; phase diagrams; run\ntrajectories as alpha_D(t), theta(t) and the (alpha_D, theta) plane; the\npaper's tables, fixed points and the shape family.  The gnuplot script is\nkept beside the image (.gp).  A file that is not such a table: exit 2.\n",
     cli_cmd_plot},
};
static const size_t ncommands = sizeof commands / sizeof commands[0];

static void print_usage(FILE *fp) {
  fprintf(fp,
          "usage: vesflow <command> [options]\n"
          "       vesflow <command> --help\n"
          "       vesflow --help | --version\n\n"
          "Bifurcation and stability analysis of fluid vesicles in shear flow\n"
          "(Noguchi & Gompper, PRL 98, 128103 (2007)).\n\ncommands:\n");
  for (size_t i = 0; i < ncommands; i++)
    fprintf(fp, "  %-14s %s\n", commands[i].name, commands[i].summary);
  fprintf(fp, "\nTables are TSV on stdout or -o FILE: '#' header lines with "
              "the version,\nevery parameter and '# columns:' names, then "
              "tab-separated rows.\n"
              "exit status: 0 success, 1 numerical failure (partial output "
              "kept),\n             2 bad input (nothing written)\n");
}

/* What went to stdout through stdio (usage, --help, --version) must have
 * reached it: a write error is a failure like any other output's (exit 1),
 * not a silent success. */
static int stdout_status(int code) {
  if (fflush(stdout) == 0 && !ferror(stdout)) return code;
  fprintf(stderr, "vesflow: write error on stdout: %s\n", strerror(errno));
  return code == CLI_EXIT_OK ? CLI_EXIT_NUMERIC : code;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    print_usage(stderr);
    return CLI_EXIT_USAGE;
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
      strcmp(argv[1], "help") == 0) {
    print_usage(stdout);
    return stdout_status(CLI_EXIT_OK);
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("vesflow %s\n", VESFLOW_VERSION);
    return stdout_status(CLI_EXIT_OK);
  }
  for (size_t i = 0; i < ncommands; i++)
    if (strcmp(argv[1], commands[i].name) == 0)
      return stdout_status(commands[i].fn(&commands[i], argc - 1, argv + 1));
  fprintf(stderr, "vesflow: unknown command '%s' (see 'vesflow --help')\n",
          argv[1]);
  return CLI_EXIT_USAGE;
}
