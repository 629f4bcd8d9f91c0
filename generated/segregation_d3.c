// ----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "segregation_d3" with SymPy 1.14.0.
// Built on demand by sonine_gen.runtime.compiled (cached by the hash of this text).
// ----------------------------------------------------------------------------

/*
 * Segregation scene: the first-Sonine segregation factor Lambda (8.3) of the general d = 3
 * suspension, Lambda = Lambda_1 + g* Lambda_g_1, with D0*[1], D*[1], D^T*[1], p*, xi and what
 * sonine_gen.validity needs (relax_ratio, detT_1, nu1*, gamma0*).  Same inputs and values as
 * tracer_d3; everything else is pruned (used by sonine_gen.marginal_curve).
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
 *   5: nu1
 *   6: D0_1
 *   7: D_1
 *   8: DT_1
 *   9: relax_ratio
 *   10: Phi
 *   11: detT_1
 *   12: pstar
 *   13: xi
 *   14: Lambda_1
 *   15: Lambda_g_1
 *
 * Operations: 720 (SymPy count_ops of the emitted steps).
 * Powers: products up to |exponent| 6, else pow.
 */

#include <float.h>
#include <math.h>

#define SONINE_MAXITER 200

const char sonine_gen_meta[] = "{\"entry\": \"segregation_d3_evaluate\", \"inputs\": [[\"mu\", 0.0, Infinity, true, true, \"(0.0, inf)\"], [\"omega\", 0.0, Infinity, true, true, \"(0.0, inf)\"], [\"alpha\", 0.0, 1.0, true, false, \"(0.0, 1.0]\"], [\"alpha0\", 0.0, 1.0, true, false, \"(0.0, 1.0]\"], [\"phi\", 0.0, 0.6, true, true, \"(0.0, 0.6)\"], [\"tex\", 0.0, Infinity, true, true, \"(0.0, inf)\"]], \"outputs\": [\"theta\", \"tau0\", \"gamma\", \"gamma0\", \"zeta\", \"nu1\", \"D0_1\", \"D_1\", \"DT_1\", \"relax_ratio\", \"Phi\", \"detT_1\", \"pstar\", \"xi\", \"Lambda_1\", \"Lambda_g_1\"], \"roots\": [\"u_theta\", \"tau0_m1\"], \"scene\": \"segregation_d3\"}";

int segregation_d3_evaluate(long n, const double *const *in, double *const *out)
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
        const double _c2_6 = (1.0/2.0)*omega + 1.0/2.0;
        const double _c2_7 = sqrt(3.141592653589793)*chi0/sqrt(beta);
        const double _c2_8 = (4.0/3.0)*M*_c2_3*sqrt(_c2_5)*(_c2_6*_c2_6)*_c2_7;
        const double zeta0 = _c2_8*s0;  /* 2.25 */
        const double beta_dzeta0 = -1.0/6.0*_c2_7*((omega + 1.0)*(omega + 1.0))*(s0 - 2.0)*(2.0*beta*s0 - 4.0*beta - s0)/(_c2_5*sqrt(_c2_5));
        const double nu1 = _c2_8;  /* b3 */
        const double _c2_9 = (theta*theta*theta);
        const double _c2_10 = tau0*theta;
        const double _c2_11 = (theta*theta*theta*theta*theta);
        const double _c2_12 = (theta*theta*theta*theta*theta*sqrt(theta));
        const double _c2_13 = 2.0*lambda0;
        const double _c2_14 = (theta*theta*theta*theta);
        const double Delta_theta0 = -_c2_9*(_c2_10*lambda0 - _c2_10*lambda_ - 3.0*lambda0 + 3.0*lambda_*tau0)/(-_c2_11*_c2_13 - _c2_11*lambda_ + _c2_12*beta_dzeta0 - _c2_12*zeta0 + 3.0*_c2_14*lambda_);  /* d4 */
        const double relax_A = lambda_*(theta - 3.0)/(theta*sqrt(theta));
        const double relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_13);
        const double relax_ratio = relax_C/relax_A;
        const double _c2_15 = (theta*theta*theta*sqrt(theta));
        const double _c2_16 = _c2_15*zeta0;
        const double _c2_17 = _c2_13*_c2_9;
        const double _c2_18 = (theta*theta);
        const double _c2_19 = phi_dlnchi*zeta;
        const double _c2_20 = 2.0*lambda_*phi_dlnlam;
        const double _c2_21 = Delta_theta0*_c2_20;
        const double _c2_22 = _c2_20*tau0;
        const double phi_Delta_phi0 = -(Delta_theta0*_c2_19*(theta*theta*theta*theta*sqrt(theta)) + _c2_13*_c2_18*phi_dlnlam0 + _c2_14*_c2_21 + _c2_15*_c2_19*tau0 - _c2_16*phi_dlnchi0*tau0 - _c2_17*phi_dlnlam0*tau0 - _c2_18*_c2_22 - _c2_21*_c2_9 + _c2_22*_c2_9)/(_c2_15*beta_dzeta0 - _c2_16 - _c2_17);  /* d5 */
        const double Phi_n = zeta*(-phi_dlnR + phi_dlnchi + 1.0);
        const double L11 = gamma0 + nu1;
        const double shift_T = 2.0*gamma/theta + (1.0/2.0)*zeta;
        const double _c2_23 = (1.0/beta);
        const double X1 = 4.0*_c2_4*(_c2_6*_c2_6*_c2_6)*chi0*phi - mu*pstar + _c2_23*(Delta_theta0*M*beta*theta - M + 1.0)/M;  /* b16 */
        const double _c2_24 = L11 - shift_T;
        const double DT_1 = X1/_c2_24;  /* 4.11 */
        const double _c2_25 = (1.0/L11);
        const double D0_1 = _c2_25*tau0;  /* 4.12 */
        const double Y1_1 = DT_1*Phi_n + (1.0/2.0)*_c2_23*_c2_4*_c2_5*phi_dmu0 - dpstar*mu + phi_Delta_phi0;  /* b21 */
        const double D_1 = Y1_1*_c2_25;  /* 4.13 */
        const double detT_1 = _c2_24;
        const double _c2_26 = D0_1 + D_1;
        const double _c2_27 = 1.0/(D0_1*dpstar);
        const double Lambda_1 = _c2_27*(DT_1*dpstar - _c2_26*pstar);  /* 8.3 */
        const double Lambda_g_1 = -_c2_26*_c2_27;  /* 8.3 */
        out[0][i] = theta;  /* theta */
        out[1][i] = tau0;  /* tau0 */
        out[2][i] = gamma;  /* gamma */
        out[3][i] = gamma0;  /* gamma0 */
        out[4][i] = zeta;  /* zeta */
        out[5][i] = nu1;  /* nu1 */
        out[6][i] = D0_1;  /* D0_1 */
        out[7][i] = D_1;  /* D_1 */
        out[8][i] = DT_1;  /* DT_1 */
        out[9][i] = relax_ratio;  /* relax_ratio */
        out[10][i] = Phi_n;  /* Phi */
        out[11][i] = detT_1;  /* detT_1 */
        out[12][i] = pstar;  /* pstar */
        out[13][i] = dpstar;  /* xi */
        out[14][i] = Lambda_1;  /* Lambda_1 */
        out[15][i] = Lambda_g_1;  /* Lambda_g_1 */
    }
    return 0;
}
