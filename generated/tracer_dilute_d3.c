// ----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.
// Produced by sonine_gen.build (sonine_gen.engine.printers) from the scene "tracer_dilute_d3" with SymPy 1.14.0.
// Built on demand by sonine_gen.runtime.compiled (cached by the hash of this text).
// ----------------------------------------------------------------------------

/*
 * Dilute limit (phi -> 0 at fixed lambda) of the tracer diffusion coefficients, d = 3.
 *
 * Same outputs as the general scene.  Input ``lam`` is lambda of 2.20; then
 * gamma* = lam theta^(-1/2) and gamma0* = (omega/mu) lam theta^(-1/2) (3.10b with
 * R0/R -> 1), chi = chi0 = 1, p* = 1.  Terms proportional to phi vanish except
 * phi*Delta_phi0, which stays finite because phi dln(lambda)/dphi -> -1.
 *
 * Inputs in[j], j = 0, 1, ... (valid ranges, checked by the caller):
 *   0: mu in (0.0, inf): mass ratio m0/m
 *   1: omega in (0.0, inf): diameter ratio sigma0/sigma
 *   2: alpha in (0.0, 1.0]: grain-grain coefficient of restitution
 *   3: alpha0 in (0.0, 1.0]: tracer-grain coefficient of restitution
 *   4: lam in (0.0, inf): lambda of 2.20, the reduced drag at theta = 1 (gamma* = lambda theta^(-1/2))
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
 * Operations: 674 (SymPy count_ops of the emitted steps).
 * Powers: products up to |exponent| 6, else pow.
 */

#include <float.h>
#include <math.h>

#define SONINE_MAXITER 200

const char sonine_gen_meta[] = "{\"entry\": \"tracer_dilute_d3_evaluate\", \"inputs\": [[\"mu\", 0.0, Infinity, true, true, \"(0.0, inf)\"], [\"omega\", 0.0, Infinity, true, true, \"(0.0, inf)\"], [\"alpha\", 0.0, 1.0, true, false, \"(0.0, 1.0]\"], [\"alpha0\", 0.0, 1.0, true, false, \"(0.0, 1.0]\"], [\"lam\", 0.0, Infinity, true, true, \"(0.0, inf)\"]], \"outputs\": [\"theta\", \"tau0\", \"gamma\", \"gamma0\", \"zeta\", \"zeta0\", \"nu1\", \"nu2\", \"nu3\", \"nu4\", \"nu5\", \"nu6\", \"D0_1\", \"D0_2\", \"D_1\", \"D_2\", \"DT_1\", \"DT_2\", \"DU_1\", \"DU_2\", \"relax_ratio\", \"Phi\", \"detT_1\", \"detT_2\", \"det0_2\", \"decay_1\", \"decay_2\", \"pstar\", \"xi\", \"Lambda_1\", \"Lambda_g_1\", \"Lambda_2\", \"Lambda_g_2\"], \"roots\": [\"u_theta\", \"tau0_m1\"], \"scene\": \"tracer_dilute_d3\"}";

int tracer_dilute_d3_evaluate(long n, const double *const *in, double *const *out)
{
    for (long i = 0; i < n; ++i) {
        const double mu = in[0][i];
        const double omega = in[1][i];
        const double alpha = in[2][i];
        const double alpha0 = in[3][i];
        const double lam = in[4][i];
        const double _c0_0 = (1.0/(mu + 1.0));
        const double M = _c0_0;
        const double M0 = _c0_0*mu;
        const double lambda0 = lam*omega/mu;  /* 3.10b */
        const double zeta = (2.0/3.0)*sqrt(2.0)*sqrt(3.141592653589793)*(1.0 - alpha)*(alpha + 1.0);  /* 2.17 */
        const double eps = (1.0/2.0)*zeta/lam;  /* 2.20.1 */
        const double _c0_1 = sqrt(3.0);
        const double z_theta = (3.0/2.0)*_c0_1*eps;
        const double v_theta_guess = (2.0/3.0)*_c0_1*(cos((1.0/3.0)*acos(fmin(1.0, z_theta))) + cosh((1.0/3.0)*acosh(fmax(1.0, z_theta))) - 1.0);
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
        const double gamma = _c1_0*lam;
        const double _c1_1 = alpha0 - 1.0;
        const double _c1_2 = -_c1_1;
        const double one_m_alpha0 = _c1_2;
        const double _c1_3 = u_theta + 2.0;
        const double _c1_4 = _c1_3*u_theta;
        const double tau0_m1_start = fmax(_c1_4, _c1_1/(M*_c1_2 + 2.0*M0));
        const double _c1_5 = mu + 1.0;
        const double _c1_6 = alpha0 + 1.0;
        const double _c1_7 = sqrt(3.141592653589793)*M*_c1_6*((omega + 1.0)*(omega + 1.0))/sqrt(mu);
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
        const double s0 = M0*_c2_2*_c2_3*tau0_m1 + one_m_alpha0;
        const double _c2_4 = beta + 1.0;
        const double _c2_5 = sqrt(_c2_4);
        const double _c2_6 = sqrt(3.141592653589793);
        const double _c2_7 = _c2_6/sqrt(beta);
        const double _c2_8 = _c2_3*(((1.0/2.0)*omega + 1.0/2.0)*((1.0/2.0)*omega + 1.0/2.0));
        const double _c2_9 = M*_c2_8;
        const double _c2_10 = _c2_7*_c2_9;
        const double _c2_11 = (4.0/3.0)*_c2_10*_c2_5;
        const double zeta0 = _c2_11*s0;  /* 2.25 */
        const double _c2_12 = (1.0/(_c2_4*sqrt(_c2_4)));
        const double _c2_13 = _c2_12*_c2_7;
        const double beta_dzeta0 = -1.0/6.0*_c2_13*((omega + 1.0)*(omega + 1.0))*(s0 - 2.0)*(2.0*beta*s0 - 4.0*beta - s0);
        const double nu1 = _c2_11;  /* b3 */
        const double _c2_14 = (1.0/_c2_5);
        const double _c2_15 = (2.0/3.0)*_c2_14;
        const double nu2 = _c2_10*_c2_15;  /* b4 */
        const double _c2_16 = (M*M);
        const double _c2_17 = _c2_16*_c2_6*_c2_8*(beta*beta*sqrt(beta))/M0;
        const double nu3 = -_c2_15*_c2_17;  /* b5 */
        const double _c2_18 = beta*s0;
        const double _c2_19 = (beta*beta);
        const double _c2_20 = (s0*s0);
        const double nu4 = (2.0/15.0)*_c2_13*_c2_9*(33.0*_c2_18 + 30.0*_c2_19 + 12.0*_c2_20 + 16.0*beta - 6.0*s0 + 13.0);  /* b11 */
        const double nu5 = (4.0/15.0)*_c2_10*_c2_14*(5.0*_c2_18 + 4.0*_c2_20 - 2.0*s0 + 1.0);  /* b12 */
        const double nu6 = -2.0/5.0*_c2_12*_c2_17*(1.0 - s0)*(9.0 - 4.0*s0);  /* b13 */
        const double _c2_21 = (theta*theta*theta);
        const double _c2_22 = tau0*theta;
        const double _c2_23 = (theta*theta*theta*theta*theta);
        const double _c2_24 = (theta*theta*theta*theta*theta*sqrt(theta));
        const double _c2_25 = (theta*theta*theta*theta);
        const double _c2_26 = 2.0*lambda0;
        const double Delta_theta0 = -_c2_21*(-_c2_22*lam + 3.0*lam*tau0 + lambda0*tau0*theta - 3.0*lambda0)/(-_c2_23*_c2_26 - _c2_23*lam + _c2_24*beta_dzeta0 - _c2_24*zeta0 + 3.0*_c2_25*lam);  /* d4 */
        const double relax_A = lam*(theta - 3.0)/(theta*sqrt(theta));
        const double relax_C = _c2_1*(_c2_0*beta_dzeta0 - _c2_0*zeta0 - _c2_26);
        const double relax_ratio = relax_C/relax_A;
        const double _c2_27 = (theta*theta*theta*sqrt(theta));
        const double _c2_28 = (theta*theta);
        const double _c2_29 = 2.0*lam;
        const double phi_Delta_phi0 = -(2.0*Delta_theta0*_c2_21*lam - Delta_theta0*_c2_25*_c2_29 - _c2_21*_c2_29*tau0 + 2.0*_c2_21*lambda0*tau0 - _c2_26*_c2_28 + 2.0*_c2_28*lam*tau0)/(-_c2_21*_c2_26 + _c2_27*beta_dzeta0 - _c2_27*zeta0);  /* d5 */
        const double _c2_30 = sqrt(2.0);
        const double nu_kappa = (8.0/15.0)*_c2_30*_c2_6*(49.0/16.0 - 33.0/16.0*alpha)*(alpha + 1.0);  /* a7 */
        const double a_star = (1.0/(gamma + nu_kappa - 3.0/2.0*zeta));  /* a5 */
        const double c_star = a_star*zeta/(3.0*gamma + nu_kappa);  /* a6 */
        const double L11 = gamma0 + nu1;
        const double _c2_31 = (tau0*tau0);
        const double L12 = _c2_31*nu2;
        const double _c2_32 = 2.0/theta;
        const double _c2_33 = (1.0/(M0*M0));
        const double _c2_34 = _c2_16*_c2_19*_c2_33;
        const double L21 = _c2_2*_c2_32*_c2_34*gamma0*(_c2_22 - 1.0) + nu5/_c2_31;  /* b15 */
        const double L22 = 3.0*gamma0 + nu4;
        const double shift_T = _c2_32*gamma + (1.0/2.0)*zeta;
        const double _c2_35 = M*beta;
        const double _c2_36 = Delta_theta0*_c2_35*theta - M + 1.0;
        const double X1 = -mu + _c2_36/(M*beta);  /* b16 */
        const double X2 = _c2_33*_c2_35*_c2_36;  /* b17 */
        const double _c2_37 = (1.0/mu);
        const double gamma0_m_gamma = _c2_37*gamma*(-mu + omega);  /* 3.9 */
        const double _c2_38 = L11 - shift_T;
        const double DT_1 = X1/_c2_38;  /* 4.11 */
        const double _c2_39 = L12*L21;
        const double _c2_40 = L11*L22 - L11*shift_T - L22*shift_T - _c2_39 + (shift_T*shift_T);
        const double _c2_41 = (1.0/_c2_40);
        const double _c2_42 = _c2_31*nu3;
        const double _c2_43 = _c2_42*a_star;
        const double DT_2 = _c2_41*(-L12*X2 + L12*a_star*nu6 + L22*X1 - L22*_c2_43 - X1*shift_T + _c2_31*a_star*nu3*shift_T);  /* b18 */
        const double _c2_44 = a_star*nu6;
        const double a0_2 = _c2_41*(L11*X2 - L11*_c2_44 - L21*X1 + L21*_c2_43 - X2*shift_T + _c2_44*shift_T);  /* b22.3 */
        const double _c2_45 = (1.0/L11);
        const double D0_1 = _c2_45*tau0;  /* 4.12 */
        const double _c2_46 = L11*L22 - _c2_39;
        const double _c2_47 = (1.0/_c2_46);
        const double _c2_48 = L22*_c2_47;
        const double D0_2 = _c2_48*tau0;  /* b20 */
        const double DU_1 = _c2_45*gamma0_m_gamma;  /* 4.14 */
        const double DU_2 = _c2_48*gamma0_m_gamma;  /* b25 */
        const double _c2_49 = -mu + phi_Delta_phi0;
        const double Y1_1 = DT_1*zeta + _c2_49;  /* b21 */
        const double Y1_2 = DT_2*zeta + _c2_49;  /* b22.1 */
        const double Y2_2 = _c2_34*phi_Delta_phi0 + a0_2*zeta;  /* b22.2 */
        const double D_1 = Y1_1*_c2_45;  /* 4.13 */
        const double D_2 = _c2_47*(-L12*Y2_2 + L12*c_star*nu6 + L22*Y1_2 - L22*_c2_42*c_star);  /* b22 */
        const double detT_1 = _c2_38;
        const double detT_2 = _c2_40;
        const double det0_2 = _c2_46;
        const double _c2_50 = (1.0/4.0)*_c2_30*_c2_37;
        const double decay_1 = D0_1*_c2_50;  /* 6.7 */
        const double decay_2 = D0_2*_c2_50;  /* 6.7 */
        const double _c2_51 = (1.0/D0_1);
        const double _c2_52 = D0_1 + D_1;
        const double Lambda_1 = _c2_51*(DT_1 - _c2_52);  /* 8.3 */
        const double Lambda_g_1 = -_c2_51*_c2_52;  /* 8.3 */
        const double _c2_53 = (1.0/D0_2);
        const double _c2_54 = D0_2 + D_2;
        const double Lambda_2 = _c2_53*(DT_2 - _c2_54);  /* 8.3 */
        const double Lambda_g_2 = -_c2_53*_c2_54;  /* 8.3 */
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
        out[21][i] = zeta;  /* Phi */
        out[22][i] = detT_1;  /* detT_1 */
        out[23][i] = detT_2;  /* detT_2 */
        out[24][i] = det0_2;  /* det0_2 */
        out[25][i] = decay_1;  /* decay_1 */
        out[26][i] = decay_2;  /* decay_2 */
        out[27][i] = 1.0;  /* pstar */
        out[28][i] = 1.0;  /* xi */
        out[29][i] = Lambda_1;  /* Lambda_1 */
        out[30][i] = Lambda_g_1;  /* Lambda_g_1 */
        out[31][i] = Lambda_2;  /* Lambda_2 */
        out[32][i] = Lambda_g_2;  /* Lambda_g_2 */
    }
    return 0;
}
