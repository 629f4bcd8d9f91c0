// ----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "tracer_d3" with SymPy 1.14.0.
// Built on demand by sonine_gen.runtime.compiled (cached by the hash of this text).
// ----------------------------------------------------------------------------

/*
 * Tracer diffusion coefficients of a moderately dense granular suspension, d = 3.
 *
 * First (``*_1``) and second (``*_2``) Sonine approximations of the reduced coefficients
 * D0*, D*, D^T*, D_U* (4.8-4.9), with the steady state theta = T/T_ex (2.18), tau0 = T0/T
 * (2.29), gamma* = lambda theta^(-1/2), gamma0* = lambda0 theta^(-1/2), zeta* (2.17),
 * zeta0* (2.27) and the collision frequencies nu1*..nu6* (Appendix C).  Closures 5.1-5.3,
 * 2.10, 2.21-2.22.  Paper: ../shared/paper/000_2d0c5526e7e48afd.txt; corrections of its
 * misprints: docs/errata.md.
 *
 * Inputs in[j], j = 0, 1, ... (valid ranges, checked by the caller):
 *   0: mu in (0.0, inf): mass ratio m0/m
 *   1: omega in (0.0, inf): diameter ratio sigma0/sigma
 *   2: alpha in (0.0, 1.0]: grain-grain coefficient of restitution
 *   3: alpha0 in (0.0, 1.0]: tracer-grain coefficient of restitution
 *   4: phi in (0.0, 0.6): solid volume fraction (2.9)
 *   5: tex in (0.0, inf): reduced bath temperature T_ex* (2.20)
 *
 * Outputs out[k]:
 *   0: theta
 *   1: tau0
 *   2: gamma
 *   3: gamma0
 *   4: zeta
 *   5: zeta0
 *   6: nu1
 *   7: nu2
 *   8: nu3
 *   9: nu4
 *   10: nu5
 *   11: nu6
 *   12: D0_1
 *   13: D0_2
 *   14: D_1
 *   15: D_2
 *   16: DT_1
 *   17: DT_2
 *   18: DU_1
 *   19: DU_2
 *   20: relax_ratio
 *   21: Phi
 *   22: detT_1
 *   23: detT_2
 *   24: det0_2
 *   25: decay_1
 *   26: decay_2
 *   27: pstar
 *   28: xi
 *   29: Lambda_1
 *   30: Lambda_g_1
 *   31: Lambda_2
 *   32: Lambda_g_2
 *
 * Operations: 1140 (SymPy count_ops of the emitted steps).
 * Powers: products up to |exponent| 6, else pow.
 */

#include <float.h>
#include <math.h>

#define SONINE_MAXITER 200

const char sonine_gen_meta[] = "{\"entry\": \"tracer_d3_evaluate\", \"inputs\": [[\"mu\", 0.0, Infinity, true, true, \"(0.0, inf)\"], [\"omega\", 0.0, Infinity, true, true, \"(0.0, inf)\"], [\"alpha\", 0.0, 1.0, true, false, \"(0.0, 1.0]\"], [\"alpha0\", 0.0, 1.0, true, false, \"(0.0, 1.0]\"], [\"phi\", 0.0, 0.6, true, true, \"(0.0, 0.6)\"], [\"tex\", 0.0, Infinity, true, true, \"(0.0, inf)\"]], \"outputs\": [\"theta\", \"tau0\", \"gamma\", \"gamma0\", \"zeta\", \"zeta0\", \"nu1\", \"nu2\", \"nu3\", \"nu4\", \"nu5\", \"nu6\", \"D0_1\", \"D0_2\", \"D_1\", \"D_2\", \"DT_1\", \"DT_2\", \"DU_1\", \"DU_2\", \"relax_ratio\", \"Phi\", \"detT_1\", \"detT_2\", \"det0_2\", \"decay_1\", \"decay_2\", \"pstar\", \"xi\", \"Lambda_1\", \"Lambda_g_1\", \"Lambda_2\", \"Lambda_g_2\"], \"roots\": [\"u_theta\", \"tau0_m1\"], \"scene\": \"tracer_d3\"}";

int tracer_d3_evaluate(long n, const double *const *in, double *const *out)
{
    for (long i = 0; i < n; ++i) {
        const double mu = in[0][i];
        const double omega = in[1][i];
        const double alpha = in[2][i];
        const double alpha0 = in[3][i];
        const double phi = in[4][i];
        const double tex = in[5][i];
        const double _c0_0 = (1.0/(mu + 1.0));
        const double M = _c0_0;
        const double M0 = _c0_0*mu;
        const double _c0_1 = (1.0/2.0)*phi;
        const double _c0_2 = 1.0 - _c0_1;
        const double _c0_3 = 1.0 - phi;
        const double _c0_4 = (_c0_3*_c0_3*_c0_3);
        const double _c0_5 = (1.0/_c0_4);
        const double _c0_6 = _c0_2*_c0_5;
        const double chi = _c0_6;  /* 5.1 */
        const double _c0_7 = (1.0/_c0_3);
        const double _c0_8 = (_c0_3*_c0_3);
        const double _c0_9 = (1.0/_c0_8);
        const double _c0_10 = _c0_9*phi;
        const double _c0_11 = omega + 1.0;
        const double _c0_12 = (1.0/_c0_11);
        const double _c0_13 = 3.0*omega;
        const double _c0_14 = _c0_12*_c0_13;
        const double _c0_15 = (phi*phi);
        const double _c0_16 = (omega*omega);
        const double _c0_17 = _c0_16/(_c0_11*_c0_11);
        const double _c0_18 = _c0_15*_c0_17;
        const double chi0 = _c0_10*_c0_14 + 2.0*_c0_18*_c0_5 + _c0_7;  /* 5.2 */
        const double _c0_19 = 10.0*_c0_7;
        const double _c0_20 = sqrt(phi);
        const double _c0_21 = (3.0/2.0)*_c0_20 + 1.0;
        const double R = _c0_19*phi + _c0_21*_c0_4;  /* 2.10 */
        const double phi_dR = phi*(10.0*_c0_10 + _c0_19 - 3.0*_c0_21*_c0_8 + (3.0/4.0)*_c0_4/_c0_20);
        const double _c0_22 = R - 1.0;
        const double _c0_23 = omega - 1.0;
        const double _c0_24 = _c0_23*(omega*(-1137.0/125.0*_c0_15 + (5669.0/500.0)*(phi*phi*phi) + (133.0/50.0)*phi) + 1.0);
        const double R0 = R + _c0_22*_c0_24;  /* 2.21 */
        const double phi_dR0 = _c0_22*_c0_23*omega*phi*((17007.0/500.0)*_c0_15 - 2274.0/125.0*phi + 133.0/50.0) + phi_dR*(_c0_24 + 1.0);
        const double phi_dlnchi = -_c0_1/_c0_2 + 3.0*_c0_7*phi;
        const double _c0_25 = 6.0*phi;
        const double _c0_26 = _c0_5*phi;
        const double _c0_27 = (1.0/(_c0_3*_c0_3*_c0_3*_c0_3));
        const double phi_dlnchi0 = phi*(_c0_12*_c0_25*_c0_5*omega + _c0_14*_c0_9 + 4.0*_c0_17*_c0_26 + 6.0*_c0_18*_c0_27 + _c0_9)/chi0;
        const double _c0_28 = alpha + 1.0;
        const double _c0_29 = 2.0*_c0_28*_c0_6;
        const double _c0_30 = _c0_29*phi + 1.0;
        const double pstar = _c0_30;  /* 3.15 */
        const double dpstar = _c0_30 + phi*(_c0_2*_c0_25*_c0_27*_c0_28 - _c0_26*_c0_28 + _c0_29);
        const double _c0_31 = 2.0 - phi;
        const double _c0_32 = 3.0*_c0_15 - _c0_25 + 1.0;
        const double phi_dmu0 = phi*(_c0_10*_c0_13 + 3.0*_c0_16*(-_c0_10 + 2.0*_c0_31*_c0_5*phi + _c0_31*_c0_9 - _c0_7) + 3.0*_c0_7*omega + _c0_7 - (omega*omega*omega)*(_c0_26*(_c0_25 - 6.0) + 3.0*_c0_27*_c0_32*phi + _c0_32*_c0_5 - 2.0*_c0_7));  /* 5.3 */
        const double _c0_33 = sqrt(2.0);
        const double lambda_ = (1.0/12.0)*3.141592653589793*R*_c0_33/(phi*sqrt(tex));  /* 2.20 */
        const double _c0_34 = (1.0/R);
        const double lambda0 = R0*_c0_34*lambda_*omega/mu;  /* 3.10b */
        const double phi_dlnR = _c0_34*phi_dR;
        const double phi_dlnlam = _c0_34*phi_dR - 1.0;
        const double phi_dlnlam0 = -1.0 + phi_dR0/R0;
        const double zeta = (2.0/3.0)*sqrt(3.141592653589793)*_c0_28*_c0_33*chi*(1.0 - alpha);  /* 2.17 */
        const double eps = (1.0/2.0)*zeta/lambda_;  /* 2.20.1 */
        const double _c0_35 = sqrt(3.0);
        const double z_theta = (3.0/2.0)*_c0_35*eps;
        const double v_theta_guess = (2.0/3.0)*_c0_35*(cos((1.0/3.0)*acos(fmin(1.0, z_theta))) + cosh((1.0/3.0)*acosh(fmax(1.0, z_theta))) - 1.0);
        const double _h0_0 = -eps;
        /* u_theta: root of its residual (2.18); theta = (1+u)^-2 solves 2.18 */
        double _x0_u_theta = fmin(pow(eps, 1.0/3.0), (1.0/2.0)*eps);
        {
            const double u_theta = eps/(v_theta_guess*(v_theta_guess + 1.0));
            const double _r1_0 = 3.0*(u_theta*u_theta);
            const double f = _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2.0*u_theta;
            const double fp = _r1_0 + 6.0*u_theta + 2.0;
            const double g = u_theta - f/fp;
            if (fp > 0.0 && g < _x0_u_theta) _x0_u_theta = g;
        }
        double u_theta = _x0_u_theta;
        {
            int it;
            for (it = 0; it < SONINE_MAXITER; ++it) {
                const double _r1_0 = 3.0*(u_theta*u_theta);
                const double f = _h0_0 + _r1_0 + (u_theta*u_theta*u_theta) + 2.0*u_theta;
                const double fp = _r1_0 + 6.0*u_theta + 2.0;
                const double step = f/fp;
                u_theta = u_theta - step;
                if (fabs(step) <= 4.0*DBL_EPSILON*fabs(u_theta) || step <= 0.0) break;
            }
            if (it == SONINE_MAXITER) return 1;
        }
        const double theta = (1.0/((u_theta + 1.0)*(u_theta + 1.0)));  /* 2.18 */
        const double _c1_0 = (1.0/sqrt(theta));
        const double gamma = _c1_0*lambda_;
        const double _c1_1 = alpha0 - 1.0;
        const double _c1_2 = -_c1_1;
        const double one_m_alpha0 = _c1_2;
        const double _c1_3 = u_theta + 2.0;
        const double _c1_4 = _c1_3*u_theta;
        const double tau0_m1_start = fmax(_c1_4, _c1_1/(M*_c1_2 + 2.0*M0));
        const double _c1_5 = mu + 1.0;
        const double _c1_6 = alpha0 + 1.0;
        const double _c1_7 = sqrt(3.141592653589793)*M*_c1_6*chi0*((omega + 1.0)*(omega + 1.0))/sqrt(mu);
        const double _c1_8 = (1.0/3.0)*_c1_7;
        const double P_start = _c1_8*sqrt(_c1_5 + tau0_m1_start);
        const double _c1_9 = -2.0*_c1_0*_c1_3*lambda0*u_theta;
        const double _c1_10 = 2.0*_c1_0*lambda0;
        const double _c1_11 = M0*_c1_6 + one_m_alpha0;
        const double tau0_m1_guess1 = (-P_start*one_m_alpha0 - _c1_9)/(P_start*_c1_11 + _c1_10);
        const double _c1_12 = sqrt(_c1_5 + tau0_m1_guess1);
        const double _c1_13 = _c1_11*_c1_8;
        const double tau0_m1_guess = (-_c1_12*_c1_8*one_m_alpha0 - _c1_9)/(_c1_10 + _c1_12*_c1_13);
        const double _h1_0 = -_c1_4;
        const double _h1_1 = _c1_10;
        const double _h1_2 = _c1_5;
        const double _h1_3 = _c1_11;
        const double _h1_4 = _c1_8;
        const double _h1_5 = _c1_13;
        const double _h1_6 = (1.0/6.0)*_c1_7;
        /* tau0_m1: root of its residual (2.29); tau0 - 1, tau0 = T0/T the temperature ratio */
        double _x0_tau0_m1 = tau0_m1_start;
        {
            const double tau0_m1 = tau0_m1_guess;
            const double _r2_0 = sqrt(_h1_2 + tau0_m1);
            const double _r2_1 = _h1_3*tau0_m1 + one_m_alpha0;
            const double f = _h1_1*(_h1_0 + tau0_m1) + _h1_4*_r2_0*_r2_1;
            const double fp = _h1_1 + _h1_5*_r2_0 + _h1_6*_r2_1/_r2_0;
            const double g = tau0_m1 - f/fp;
            if (fp > 0.0 && g < _x0_tau0_m1) _x0_tau0_m1 = g;
        }
        double tau0_m1 = _x0_tau0_m1;
        {
            int it;
            for (it = 0; it < SONINE_MAXITER; ++it) {
                const double _r2_0 = sqrt(_h1_2 + tau0_m1);
                const double _r2_1 = _h1_3*tau0_m1 + one_m_alpha0;
                const double f = _h1_1*(_h1_0 + tau0_m1) + _h1_4*_r2_0*_r2_1;
                const double fp = _h1_1 + _h1_5*_r2_0 + _h1_6*_r2_1/_r2_0;
                const double step = f/fp;
                tau0_m1 = tau0_m1 - step;
                if (fabs(step) <= 4.0*DBL_EPSILON*fabs(tau0_m1) || step <= 0.0) break;
            }
            if (it == SONINE_MAXITER) return 2;
        }
        const double tau0 = tau0_m1 + 1.0;  /* 2.29 */
        const double _c2_0 = sqrt(theta);
        const double _c2_1 = (1.0/_c2_0);
        const double gamma0 = _c2_1*lambda0;
        const double _c2_2 = (1.0/tau0);
        const double beta = _c2_2*mu;  /* 2.28 */
        const double _c2_3 = alpha0 + 1.0;
        const double _c2_4 = M0*_c2_3;
        const double s0 = _c2_2*_c2_4*tau0_m1 + one_m_alpha0;
        const double _c2_5 = beta + 1.0;
        const double _c2_6 = sqrt(_c2_5);
        const double _c2_7 = sqrt(3.141592653589793);
        const double _c2_8 = _c2_7*chi0;
        const double _c2_9 = _c2_8/sqrt(beta);
        const double _c2_10 = (1.0/2.0)*omega + 1.0/2.0;
        const double _c2_11 = (_c2_10*_c2_10)*_c2_3;
        const double _c2_12 = M*_c2_11;
        const double _c2_13 = _c2_12*_c2_9;
        const double _c2_14 = (4.0/3.0)*_c2_13*_c2_6;
        const double zeta0 = _c2_14*s0;  /* 2.25 */
        const double _c2_15 = (1.0/(_c2_5*sqrt(_c2_5)));
        const double _c2_16 = _c2_15*_c2_9;
        const double beta_dzeta0 = -1.0/6.0*_c2_16*((omega + 1.0)*(omega + 1.0))*(s0 - 2.0)*(2.0*beta*s0 - 4.0*beta - s0);
        const double nu1 = _c2_14;  /* b3 */
        const double _c2_17 = (1.0/_c2_6);
        const double _c2_18 = (2.0/3.0)*_c2_17;
        const double nu2 = _c2_13*_c2_18;  /* b4 */
        const double _c2_19 = (M*M);
        const double _c2_20 = (1.0/M0);
        const double _c2_21 = _c2_19*_c2_20;
        const double _c2_22 = _c2_11*_c2_21*_c2_8*(beta*beta*sqrt(beta));
        const double nu3 = -_c2_18*_c2_22;  /* b5 */
        const double _c2_23 = beta*s0;
        const double _c2_24 = (beta*beta);
        const double _c2_25 = (s0*s0);
        const double nu4 = (2.0/15.0)*_c2_12*_c2_16*(33.0*_c2_23 + 30.0*_c2_24 + 12.0*_c2_25 + 16.0*beta - 6.0*s0 + 13.0);  /* b11 */
        const double nu5 = (4.0/15.0)*_c2_13*_c2_17*(5.0*_c2_23 + 4.0*_c2_25 - 2.0*s0 + 1.0);  /* b12 */
        const double nu6 = -2.0/5.0*_c2_15*_c2_22*(1.0 - s0)*(9.0 - 4.0*s0);  /* b13 */
        const double _c2_26 = (theta*theta*theta);
        const double _c2_27 = tau0*theta;
        const double _c2_28 = (theta*theta*theta*theta*theta);
        const double _c2_29 = (theta*theta*theta*theta*theta*sqrt(theta));
        const double _c2_30 = 2.0*lambda0;
        const double _c2_31 = (theta*theta*theta*theta);
        const double Delta_theta0 = -_c2_26*(_c2_27*lambda0 - _c2_27*lambda_ - 3.0*lambda0 + 3.0*lambda_*tau0)/(-_c2_28*_c2_30 - _c2_28*lambda_ + _c2_29*beta_dzeta0 - _c2_29*zeta0 + 3.0*_c2_31*lambda_);  /* d4 */
        const double relax_A = lambda_*(theta - 3.0)/(theta*sqrt(theta));
        const double relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_30);
        const double relax_ratio = relax_C/relax_A;
        const double _c2_32 = (theta*theta*theta*sqrt(theta));
        const double _c2_33 = _c2_32*zeta0;
        const double _c2_34 = _c2_26*_c2_30;
        const double _c2_35 = (theta*theta);
        const double _c2_36 = phi_dlnchi*zeta;
        const double _c2_37 = 2.0*lambda_*phi_dlnlam;
        const double _c2_38 = Delta_theta0*_c2_37;
        const double _c2_39 = _c2_37*tau0;
        const double phi_Delta_phi0 = -(Delta_theta0*_c2_36*(theta*theta*theta*theta*sqrt(theta)) - _c2_26*_c2_38 + _c2_26*_c2_39 + _c2_30*_c2_35*phi_dlnlam0 + _c2_31*_c2_38 + _c2_32*_c2_36*tau0 - _c2_33*phi_dlnchi0*tau0 - _c2_34*phi_dlnlam0*tau0 - _c2_35*_c2_39)/(_c2_32*beta_dzeta0 - _c2_33 - _c2_34);  /* d5 */
        const double _c2_40 = sqrt(2.0);
        const double _c2_41 = alpha + 1.0;
        const double nu_kappa = (8.0/15.0)*_c2_40*_c2_41*_c2_7*chi*(49.0/16.0 - 33.0/16.0*alpha);  /* a7 */
        const double _c2_42 = chi*phi;
        const double a_star = ((3.0/5.0)*(_c2_41*_c2_41)*_c2_42*(2.0*alpha - 1.0) + 1.0)/(gamma + nu_kappa - 3.0/2.0*zeta);  /* a5 */
        const double Phi_n = zeta*(-phi_dlnR + phi_dlnchi + 1.0);
        const double c_star = (Phi_n*a_star + (6.0/5.0)*_c2_41*_c2_42*alpha*(alpha - 1.0)*((1.0/2.0)*phi_dlnchi + 1.0))/(3.0*gamma + nu_kappa);  /* a6 */
        const double L11 = gamma0 + nu1;
        const double _c2_43 = (tau0*tau0);
        const double L12 = _c2_43*nu2;
        const double _c2_44 = 2.0/theta;
        const double _c2_45 = (1.0/(M0*M0));
        const double _c2_46 = _c2_19*_c2_24*_c2_45;
        const double L21 = _c2_2*_c2_44*_c2_46*gamma0*(_c2_27 - 1.0) + nu5/_c2_43;  /* b15 */
        const double L22 = 3.0*gamma0 + nu4;
        const double shift_T = _c2_44*gamma + (1.0/2.0)*zeta;
        const double _c2_47 = (_c2_10*_c2_10*_c2_10)*chi0*phi;
        const double _c2_48 = (1.0/beta);
        const double _c2_49 = M*beta;
        const double _c2_50 = Delta_theta0*_c2_49*theta - M + 1.0;
        const double X1 = 4.0*_c2_4*_c2_47 - mu*pstar + _c2_48*_c2_50/M;  /* b16 */
        const double _c2_51 = 2.0*M;
        const double _c2_52 = _c2_51*alpha0;
        const double X2 = (12.0/5.0)*(M*M*M)*_c2_20*_c2_24*(_c2_3*_c2_3)*_c2_47*(_c2_51*beta + _c2_51 + _c2_52*beta + _c2_52 - 3.0) + _c2_45*_c2_49*_c2_50;  /* b17 */
        const double _c2_53 = (1.0/mu);
        const double gamma0_m_gamma = _c2_53*gamma*(R*(-mu + omega) + omega*(R - 1.0)*(omega - 1.0)*(omega*((5669.0/500.0)*(phi*phi*phi) - 1137.0/125.0*(phi*phi) + (133.0/50.0)*phi) + 1.0))/R;  /* 3.9 */
        const double _c2_54 = L11 - shift_T;
        const double DT_1 = X1/_c2_54;  /* 4.11 */
        const double _c2_55 = L12*L21;
        const double _c2_56 = L11*L22 - L11*shift_T - L22*shift_T - _c2_55 + (shift_T*shift_T);
        const double _c2_57 = (1.0/_c2_56);
        const double _c2_58 = _c2_43*nu3;
        const double _c2_59 = _c2_58*a_star;
        const double DT_2 = _c2_57*(-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_59 - X1*shift_T + _c2_43*a_star*nu3*shift_T);  /* b18 */
        const double _c2_60 = a_star*nu6;
        const double a0_2 = _c2_57*(L11*X2 - L11*_c2_60 - L21*X1 + L21*_c2_59 - X2*shift_T + _c2_60*shift_T);  /* b22.3 */
        const double _c2_61 = (1.0/L11);
        const double D0_1 = _c2_61*tau0;  /* 4.12 */
        const double _c2_62 = L11*L22 - _c2_55;
        const double _c2_63 = (1.0/_c2_62);
        const double _c2_64 = L22*_c2_63;
        const double D0_2 = _c2_64*tau0;  /* b20 */
        const double DU_1 = _c2_61*gamma0_m_gamma;  /* 4.14 */
        const double DU_2 = _c2_64*gamma0_m_gamma;  /* b25 */
        const double _c2_65 = (1.0/2.0)*_c2_4*_c2_48*_c2_5*phi_dmu0 - dpstar*mu + phi_Delta_phi0;
        const double Y1_1 = DT_1*Phi_n + _c2_65;  /* b21 */
        const double Y1_2 = DT_2*Phi_n + _c2_65;  /* b22.1 */
        const double _c2_66 = M*alpha0;
        const double _c2_67 = M + _c2_49 + _c2_66*beta + _c2_66;
        const double Y2_2 = Phi_n*a0_2 + (3.0/10.0)*_c2_21*_c2_3*beta*phi_dmu0*(_c2_67 - 2.0)*(_c2_67 - 1.0) + _c2_46*phi_Delta_phi0;  /* b22.2 */
        const double D_1 = Y1_1*_c2_61;  /* 4.13 */
        const double D_2 = _c2_63*(-L12*Y2_2 + L12*c_star*nu6 + L22*Y1_2 - L22*_c2_58*c_star);  /* b22 */
        const double detT_1 = _c2_54;
        const double detT_2 = _c2_56;
        const double det0_2 = _c2_62;
        const double _c2_68 = (1.0/4.0)*_c2_40*_c2_53;
        const double decay_1 = D0_1*_c2_68;  /* 6.7 */
        const double decay_2 = D0_2*_c2_68;  /* 6.7 */
        const double _c2_69 = D0_1 + D_1;
        const double _c2_70 = (1.0/dpstar);
        const double _c2_71 = _c2_70/D0_1;
        const double Lambda_1 = _c2_71*(DT_1*dpstar - _c2_69*pstar);  /* 8.3 */
        const double Lambda_g_1 = -_c2_69*_c2_71;  /* 8.3 */
        const double _c2_72 = D0_2 + D_2;
        const double _c2_73 = _c2_70/D0_2;
        const double Lambda_2 = _c2_73*(DT_2*dpstar - _c2_72*pstar);  /* 8.3 */
        const double Lambda_g_2 = -_c2_72*_c2_73;  /* 8.3 */
        out[0][i] = theta;  /* theta */
        out[1][i] = tau0;  /* tau0 */
        out[2][i] = gamma;  /* gamma */
        out[3][i] = gamma0;  /* gamma0 */
        out[4][i] = zeta;  /* zeta */
        out[5][i] = zeta0;  /* zeta0 */
        out[6][i] = nu1;  /* nu1 */
        out[7][i] = nu2;  /* nu2 */
        out[8][i] = nu3;  /* nu3 */
        out[9][i] = nu4;  /* nu4 */
        out[10][i] = nu5;  /* nu5 */
        out[11][i] = nu6;  /* nu6 */
        out[12][i] = D0_1;  /* D0_1 */
        out[13][i] = D0_2;  /* D0_2 */
        out[14][i] = D_1;  /* D_1 */
        out[15][i] = D_2;  /* D_2 */
        out[16][i] = DT_1;  /* DT_1 */
        out[17][i] = DT_2;  /* DT_2 */
        out[18][i] = DU_1;  /* DU_1 */
        out[19][i] = DU_2;  /* DU_2 */
        out[20][i] = relax_ratio;  /* relax_ratio */
        out[21][i] = Phi_n;  /* Phi */
        out[22][i] = detT_1;  /* detT_1 */
        out[23][i] = detT_2;  /* detT_2 */
        out[24][i] = det0_2;  /* det0_2 */
        out[25][i] = decay_1;  /* decay_1 */
        out[26][i] = decay_2;  /* decay_2 */
        out[27][i] = pstar;  /* pstar */
        out[28][i] = dpstar;  /* xi */
        out[29][i] = Lambda_1;  /* Lambda_1 */
        out[30][i] = Lambda_g_1;  /* Lambda_g_1 */
        out[31][i] = Lambda_2;  /* Lambda_2 */
        out[32][i] = Lambda_g_2;  /* Lambda_g_2 */
    }
    return 0;
}
