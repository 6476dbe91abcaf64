#include "report.h"

#include "number_format.h"
#include "report_detail.h"
#include "version.h"

#include <sstream>
#include <stdexcept>
#include <vector>

// The check scripts of `design --format octave` and `--format python`: the design's model
// parameters and ArmTune's numbers (17 significant digits) as data, then a body that is the
// same for every design and rebuilds each number from the parameters on its own.

namespace armtune {

namespace {

/// A number as both languages read it back to the same double.
std::string literal(double x) { return formatNumber(x, 17); }

/// The language a script is written in; only its data lines differ in syntax.
enum class ScriptLanguage { Octave, Python };

/// A matrix literal, rows given: "[a, b; c, d]" (Octave) or "np.array([[a, b], [c, d]])".
std::string matrixLiteral(ScriptLanguage lang, const std::vector<std::vector<double>>& rows) {
    std::string out = lang == ScriptLanguage::Octave ? "[" : "np.array([";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (i > 0) {
            out += lang == ScriptLanguage::Octave ? "; " : ", ";
        }
        out += lang == ScriptLanguage::Octave ? "" : "[";
        for (std::size_t j = 0; j < rows[i].size(); ++j) {
            out += (j > 0 ? ", " : "") + literal(rows[i][j]);
        }
        out += lang == ScriptLanguage::Octave ? "" : "]";
    }
    return out + (lang == ScriptLanguage::Octave ? "]" : "])");
}

/// The body of the Octave / MATLAB script, after the data. Only the common subset of both
/// languages: % comments, ~=, single-quoted strings, fprintf, `end`, no local functions.
constexpr const char* kOctaveBody = R"(
% ---- The script's own computation, from the parameters above only. ----
% The model of eq. (1) with the payload (docs/method.md sections 3.1 and 6.1): the inertia
% about the pivot J = (m/3 + m_p) l^2 and the gravity torque (m/2 + m_p) g l sin(theta),
% linearized about theta0 in deviations: x' = A x + B (u - u0).
J = (m / 3 + mp) * l^2;
k_gravity = (m / 2 + mp) * g * l;
A = [0, 1; -k_gravity * cos(theta0) / J, -b / J];
B = [0; 1 / J];
u0 = k_gravity * sin(theta0);
if strcmp(holding, 'real-arm')
    u_ss = k_gravity * sin(theta_r);
else
    u_ss = u0 + k_gravity * cos(theta0) * (theta_r - theta0);
end

% Exact zero-order hold through the block-matrix exponential (Van Loan):
% expm([A, B; 0, 0] T) = [G, H; 0, 1].
M = expm([A, B; zeros(1, 3)] * T);
G = M(1:2, 1:2);
H = M(1:2, 3);

% Deadbeat: both closed-loop poles at z = 0 by Ackermann's formula (place() refuses repeated
% poles), K = [0 1] inv([H, G H]) G^2, and the feed-forward u_ff = u_ss + K1 theta_r.
K_db = ([0, 1] / [H, G * H]) * G^2;
uff_db = u_ss + K_db(1) * theta_r;

% Steady-state LQR, Q = diag(q1, q2): the DARE's P by dlqr from the control package (Octave)
% or the Control System Toolbox (MATLAB), else idare or dare, else the structured doubling
% algorithm here. ARMTUNE_OCTAVE_NO_CONTROL=1 in the environment skips the toolbox (to test
% the fallback). A Schur-method P can be off by far more than 1e-9 where the weights are
% extreme (relative DARE residual 3e-10 seen), so Newton (Kleinman-Hewer) steps refine it
% while they lower the residual; then K = (R + H'PH)^-1 H'PG.
Q = diag([q1, q2]);
use_toolbox = ~strcmp(getenv('ARMTUNE_OCTAVE_NO_CONTROL'), '1');
if use_toolbox && exist('OCTAVE_VERSION', 'builtin') > 0
    try
        pkg load control
    catch
        fprintf('The control package did not load; the LQR is solved in this script.\n');
    end
end
if use_toolbox && exist('dlqr') > 0
    [K_unused, P_lqr] = dlqr(G, H, Q, R);
    lqr_method = 'dlqr';
elseif use_toolbox && exist('idare') > 0
    P_lqr = idare(G, H, Q, R);
    lqr_method = 'idare';
elseif use_toolbox && exist('dare') > 0
    P_lqr = dare(G, H, Q, R);
    lqr_method = 'dare';
else
    % Each step doubles the horizon of the Riccati recursion (Chu, Fan, Lin, Wang 2004):
    % Hk tends to the stabilizing solution P.
    Ak = G;
    Gk = H * (H' / R);
    Hk = Q;
    for step = 1:200
        W = eye(2) + Gk * Hk;
        A_next = Ak * (W \ Ak);
        G_next = Gk + Ak * (W \ Gk) * Ak';
        H_next = Hk + Ak' * Hk * (W \ Ak);
        done = norm(H_next - Hk, 1) <= 1e-16 * norm(H_next, 1);
        Ak = A_next;
        Gk = (G_next + G_next') / 2;
        Hk = (H_next + H_next') / 2;
        if done
            break;
        end
    end
    P_lqr = Hk;
    lqr_method = 'the doubling algorithm in this script';
    K_try = (R + H' * P_lqr * H) \ (H' * P_lqr * G);
    if ~(max(abs(eig(G - H * K_try))) < 1)
        % Q leaves an unstable mode unseen (q1 = q2 = 0 above horizontal): the doubling
        % found a P that does not stabilize. Newton's iteration from the deadbeat gain (both
        % poles at 0, so stabilizing) converges to the stabilizing P.
        K_try = K_db;
        for step = 1:100
            Ac = G - H * K_try;
            W = Q + K_try' * R * K_try;
            P_next = reshape((eye(4) - kron(Ac', Ac')) \ W(:), 2, 2);
            P_next = (P_next + P_next') / 2;
            K_try = (R + H' * P_next * H) \ (H' * P_next * G);
            done = norm(P_next - P_lqr, 1) <= 1e-15 * norm(P_next, 1);
            P_lqr = P_next;
            if done
                break;
            end
        end
        lqr_method = 'the doubling algorithm in this script, then Newton from the deadbeat gain';
    end
end
P_lqr = (P_lqr + P_lqr') / 2;
dare_residual = @(P) norm(Q + G' * P * G - G' * P * H * ((R + H' * P * H) \ (H' * P * G)) - P, ...
                          'fro') / max(norm(P, 'fro'), realmin);
residual_first = dare_residual(P_lqr);
residual = residual_first;
newton_steps = 0;
for step = 1:5
    % One Newton step: the cost of the gain of P, from the Stein equation
    % P = Ac' P Ac + Q + K'R K, Ac = G - H K, solved on vec(P).
    K_step = (R + H' * P_lqr * H) \ (H' * P_lqr * G);
    Ac = G - H * K_step;
    W = Q + K_step' * R * K_step;
    P_next = reshape((eye(4) - kron(Ac', Ac')) \ W(:), 2, 2);
    P_next = (P_next + P_next') / 2;
    residual_next = dare_residual(P_next);
    if ~(residual_next < residual)
        break;
    end
    P_lqr = P_next;
    residual = residual_next;
    newton_steps = newton_steps + 1;
end
K_lqr = (R + H' * P_lqr * H) \ (H' * P_lqr * G);
uff_lqr = u_ss + K_lqr(1) * theta_r;

% Finite-horizon LQR: F(N) = 0 and, for k = N-1 ... 0, K(k) = (R + H'F(k+1)H)^-1 H'F(k+1)G,
% F(k) = Q + K'R K + (G - H K)' F(k+1) (G - H K); K(0) and u_ff(0) = u_ss + K1(0) theta_r.
% Once F repeats to the last bit every earlier step repeats too, so the loop stops there.
F = zeros(2);
K_fin = zeros(1, 2);
for k = N - 1:-1:0
    K_fin = (R + H' * F * H) \ (H' * F * G);
    Ac = G - H * K_fin;
    F_next = Q + K_fin' * R * K_fin + Ac' * F * Ac;
    F_next = (F_next + F_next') / 2;
    if isequal(F_next, F)
        break;
    end
    F = F_next;
end
uff_fin = u_ss + K_fin(1) * theta_r;

% ---- The comparison. ----
% Entry a of ArmTune against s of the script passes when |a - s| <= tol max(|a|, |s|, scale),
% scale the largest |entry| of ArmTune's matrix (so an entry near zero is compared to its
% matrix); for a torque that is a sum, the sum of its terms' magnitudes.
tol = 1e-9;
if strcmp(holding, 'real-arm')
    scale_uss = abs(at_u_ss);
else
    scale_uss = abs(at_u0) + abs(at_A(2, 1) / at_B(2) * (theta_r - theta0));
end
checks = cell(0, 4);
checks(end + 1, :) = {'A', at_A, A, max(abs(at_A(:)))};
checks(end + 1, :) = {'B', at_B, B, max(abs(at_B(:)))};
checks(end + 1, :) = {'u0', at_u0, u0, abs(at_u0)};
checks(end + 1, :) = {'u_ss', at_u_ss, u_ss, scale_uss};
checks(end + 1, :) = {'G', at_G, G, max(abs(at_G(:)))};
checks(end + 1, :) = {'H', at_H, H, max(abs(at_H(:)))};
checks(end + 1, :) = {'deadbeat K', at_deadbeat_K, K_db, max(abs(at_deadbeat_K))};
checks(end + 1, :) = {'deadbeat u_ff', at_deadbeat_uff, uff_db, ...
                      abs(at_u_ss) + abs(at_deadbeat_K(1) * theta_r)};
checks(end + 1, :) = {'LQR P', at_lqr_P, P_lqr, max(abs(at_lqr_P(:)))};
checks(end + 1, :) = {'LQR K', at_lqr_K, K_lqr, max(abs(at_lqr_K))};
checks(end + 1, :) = {'LQR u_ff', at_lqr_uff, uff_lqr, abs(at_u_ss) + abs(at_lqr_K(1) * theta_r)};
checks(end + 1, :) = {'finite K0', at_finite_K0, K_fin, max(abs(at_finite_K0))};
checks(end + 1, :) = {'finite u_ff0', at_finite_uff0, uff_fin, ...
                      abs(at_u_ss) + abs(at_finite_K0(1) * theta_r)};

fprintf('%-20s %25s %25s %10s\n', 'quantity', 'ArmTune', 'script', 'rel. diff');
failed = {};
worst = 0;
worst_name = '-';
count = 0;
for i = 1:size(checks, 1)
    name = checks{i, 1};
    a = checks{i, 2};
    s = checks{i, 3};
    if ~isequal(size(a), size(s))
        error('ArmTune:mismatch', 'ArmTune check FAILED: %s has the wrong size', name);
    end
    for j = 1:numel(a)
        [r, c] = ind2sub(size(a), j);
        if numel(a) == 1
            label = name;
        elseif size(a, 1) == 1 || size(a, 2) == 1
            label = sprintf('%s(%d)', name, j);
        else
            label = sprintf('%s(%d,%d)', name, r, c);
        end
        den = max([abs(a(j)), abs(s(j)), checks{i, 4}]);
        if a(j) == s(j)
            rel = 0;
        else
            rel = abs(a(j) - s(j)) / den;
        end
        flag = '';
        if ~(rel <= tol)
            flag = '  <-- differs';
            failed{end + 1} = label;
        end
        if ~(rel <= worst)
            worst = rel;
            worst_name = label;
        end
        count = count + 1;
        fprintf('%-20s %25.17g %25.17g %10.3g%s\n', label, a(j), s(j), rel, flag);
    end
end
fprintf('LQR: P by %s (relative DARE residual %.3g), %d Newton steps (%.3g).\n', ...
        lqr_method, residual_first, newton_steps, residual);
fprintf('Largest relative difference %.3g (%s).\n', worst, worst_name);
if ~isempty(failed)
    error('ArmTune:mismatch', 'ArmTune check FAILED: %s off by more than %g relative', ...
          strjoin(failed, ', '), tol);
end
fprintf('ArmTune check passed: %d numbers agree within %g relative.\n', count, tol);
)";

/// The body of the Python script, after the data.
constexpr const char* kPythonBody = R"PY(
# ---- The script's own computation, from the parameters above only. ----
# The model of eq. (1) with the payload (docs/method.md sections 3.1 and 6.1): the inertia
# about the pivot J = (m/3 + m_p) l^2 and the gravity torque (m/2 + m_p) g l sin(theta),
# linearized about theta0 in deviations: x' = A x + B (u - u0).
J = (m / 3 + mp) * l**2
k_gravity = (m / 2 + mp) * g * l
A = np.array([[0.0, 1.0], [-k_gravity * math.cos(theta0) / J, -b / J]])
B = np.array([[0.0], [1.0 / J]])
u0 = k_gravity * math.sin(theta0)
if holding == "real-arm":
    u_ss = k_gravity * math.sin(theta_r)
else:
    u_ss = u0 + k_gravity * math.cos(theta0) * (theta_r - theta0)

# Exact zero-order hold through the block-matrix exponential (Van Loan):
# expm([[A, B], [0, 0]] T) = [[G, H], [0, 1]].
M = scipy.linalg.expm(np.block([[A, B], [np.zeros((1, 3))]]) * T)
G = M[:2, :2]
H = M[:2, 2:3]

# Deadbeat: both closed-loop poles at z = 0 by Ackermann's formula,
# K = [0 1] inv([H, G H]) G^2, and the feed-forward u_ff = u_ss + K1 theta_r.
K_db = np.array([[0.0, 1.0]]) @ np.linalg.inv(np.hstack([H, G @ H])) @ G @ G
uff_db = u_ss + K_db[0, 0] * theta_r

# Steady-state LQR, Q = diag(q1, q2), R = r: the DARE's P by scipy's solve_discrete_are.
# Its Schur-method P can be off by far more than 1e-9 where the weights are extreme
# (relative DARE residual 3e-10 seen), so Newton (Kleinman-Hewer) steps refine it while they
# lower the residual; then K = (R + H'PH)^-1 H'PG and u_ff = u_ss + K1 theta_r.
Q = np.diag([q1, q2])
Rm = np.array([[r]])


def dare_residual(P):
    S = Rm + H.T @ P @ H
    E = Q + G.T @ P @ G - G.T @ P @ H @ np.linalg.solve(S, H.T @ P @ G) - P
    return np.linalg.norm(E) / max(np.linalg.norm(P), np.finfo(float).tiny)


P_lqr = scipy.linalg.solve_discrete_are(G, H, Q, Rm)
P_lqr = (P_lqr + P_lqr.T) / 2
residual_first = residual = dare_residual(P_lqr)
newton_steps = 0
for step in range(5):
    # One Newton step: the cost of the gain of P, P = Ac' P Ac + Q + K'R K with Ac = G - H K.
    K_step = np.linalg.solve(Rm + H.T @ P_lqr @ H, H.T @ P_lqr @ G)
    Ac = G - H @ K_step
    P_next = scipy.linalg.solve_discrete_lyapunov(Ac.T, Q + K_step.T @ Rm @ K_step)
    P_next = (P_next + P_next.T) / 2
    residual_next = dare_residual(P_next)
    if not residual_next < residual:
        break
    P_lqr, residual = P_next, residual_next
    newton_steps += 1
K_lqr = np.linalg.solve(Rm + H.T @ P_lqr @ H, H.T @ P_lqr @ G)
uff_lqr = u_ss + K_lqr[0, 0] * theta_r

# Finite-horizon LQR: F(N) = 0 and, for k = N-1 ... 0, K(k) = (R + H'F(k+1)H)^-1 H'F(k+1)G,
# F(k) = Q + K'R K + (G - H K)' F(k+1) (G - H K); K(0) and u_ff(0) = u_ss + K1(0) theta_r.
# Once F repeats to the last bit every earlier step repeats too, so the loop stops there.
F = np.zeros((2, 2))
K_fin = np.zeros((1, 2))
for k in range(N - 1, -1, -1):
    K_fin = np.linalg.solve(Rm + H.T @ F @ H, H.T @ F @ G)
    Ac = G - H @ K_fin
    F_next = Q + K_fin.T @ Rm @ K_fin + Ac.T @ F @ Ac
    F_next = (F_next + F_next.T) / 2
    if np.array_equal(F_next, F):
        break
    F = F_next
uff_fin = u_ss + K_fin[0, 0] * theta_r

# ---- The comparison. ----
# Entry a of ArmTune against s of the script passes when |a - s| <= tol max(|a|, |s|, scale),
# scale the largest |entry| of ArmTune's matrix (so an entry near zero is compared to its
# matrix); for a torque that is a sum, the sum of its terms' magnitudes.
tol = 1e-9
if holding == "real-arm":
    scale_uss = abs(at_u_ss)
else:
    scale_uss = abs(at_u0) + abs(at_A[1, 0] / at_B[1, 0] * (theta_r - theta0))


def largest(x):
    return float(np.max(np.abs(x)))


checks = [
    ("A", at_A, A, largest(at_A)),
    ("B", at_B, B, largest(at_B)),
    ("u0", at_u0, u0, abs(at_u0)),
    ("u_ss", at_u_ss, u_ss, scale_uss),
    ("G", at_G, G, largest(at_G)),
    ("H", at_H, H, largest(at_H)),
    ("deadbeat K", at_deadbeat_K, K_db, largest(at_deadbeat_K)),
    ("deadbeat u_ff", at_deadbeat_uff, uff_db, abs(at_u_ss) + abs(at_deadbeat_K[0, 0] * theta_r)),
    ("LQR P", at_lqr_P, P_lqr, largest(at_lqr_P)),
    ("LQR K", at_lqr_K, K_lqr, largest(at_lqr_K)),
    ("LQR u_ff", at_lqr_uff, uff_lqr, abs(at_u_ss) + abs(at_lqr_K[0, 0] * theta_r)),
    ("finite K0", at_finite_K0, K_fin, largest(at_finite_K0)),
    ("finite u_ff0", at_finite_uff0, uff_fin, abs(at_u_ss) + abs(at_finite_K0[0, 0] * theta_r)),
]

print(f"{'quantity':<20} {'ArmTune':>25} {'script':>25} {'rel. diff':>10}")
failed = []
worst, worst_name, count = 0.0, "-", 0
for name, a, s, scale in checks:
    a = np.atleast_2d(np.asarray(a, dtype=float))
    s = np.atleast_2d(np.asarray(s, dtype=float))
    if a.shape != s.shape:
        sys.exit(f"ArmTune check FAILED: {name} has the wrong shape {s.shape}")
    for (i, j), av in np.ndenumerate(a):
        sv = s[i, j]
        if a.size == 1:
            label = name
        elif a.shape[0] == 1 or a.shape[1] == 1:
            label = f"{name}({i + j + 1})"
        else:
            label = f"{name}({i + 1},{j + 1})"
        rel = 0.0 if av == sv else abs(av - sv) / max(abs(av), abs(sv), scale)
        flag = ""
        if not rel <= tol:
            flag = "  <-- differs"
            failed.append(label)
        if not rel <= worst:
            worst, worst_name = rel, label
        count += 1
        print(f"{label:<20} {av:25.17g} {sv:25.17g} {rel:10.3g}{flag}")
print(f"LQR: P by scipy.linalg.solve_discrete_are (relative DARE residual "
      f"{residual_first:.3g}), {newton_steps} Newton steps ({residual:.3g}).")
print(f"Largest relative difference {worst:.3g} ({worst_name}).")
if failed:
    print(f"ArmTune check FAILED: {', '.join(failed)} off by more than {tol:g} relative",
          file=sys.stderr)
    sys.exit(1)
print(f"ArmTune check passed: {count} numbers agree within {tol:g} relative.")
)PY";

/// The script for `lang`: its head, the parameters, ArmTune's numbers and the body.
std::string checkScript(const Evaluation& e, ScriptLanguage lang) {
    const Design& d = e.design;
    const char* what = lang == ScriptLanguage::Octave ? "octave" : "python";
    auto missing = [&](const char* controller, const std::string& error) {
        throw std::invalid_argument(std::string("--format ") + what +
                                    ": the script checks the deadbeat, the LQR and the "
                                    "finite-horizon LQR, and " +
                                    controller + " could not be designed: " + error);
    };
    if (!d.deadbeat.ok()) {
        missing("the deadbeat", d.deadbeat.error);
    }
    if (!d.lqr.ok()) {
        missing("the LQR", d.lqr.error);
    }
    if (!d.finiteLqr.ok()) {
        missing("the finite-horizon LQR", d.finiteLqr.error);
    }
    const DesignInput& in = e.input;
    const DeadbeatDesign& db = *d.deadbeat.value;
    const LqrDesign& lqr = *d.lqr.value;
    const FiniteHorizonLqr& fin = *d.finiteLqr.value;
    const bool octave = lang == ScriptLanguage::Octave;
    const std::string c = octave ? "%" : "#";
    const std::string end = octave ? ";" : "";
    const Eigen::Matrix2d A = d.model.A();
    const Eigen::Vector2d B = d.model.B();
    const Eigen::Matrix2d& G = d.discrete.G;
    const Eigen::Vector2d& H = d.discrete.H;
    auto row2 = [](const Eigen::RowVector2d& k) {
        return std::vector<std::vector<double>>{{k(0), k(1)}};
    };

    std::ostringstream out;
    if (!octave) {
        out << "#!/usr/bin/env python3\n";
    }
    out << c << " ArmTune " << ARMTUNE_VERSION << ": a check of one design in "
        << (octave ? "GNU Octave or MATLAB" : "Python (numpy, scipy)")
        << ", generated (do not edit).\n";
    report_detail::commentLines(out, "Design: " + designCaption(in), "   ", c);
    out << c << " It rebuilds the linear model (A, B, u0), G and H by ZOH, the deadbeat gains\n"
        << c << " (Ackermann), the steady-state LQR and the finite-horizon LQR's first gain from\n"
        << c << " the model parameters below, prints them beside ArmTune's numbers and "
        << (octave ? "stops with an error" : "exits 1") << "\n"
        << c << " when one differs by more than 1e-9 relative (README.md, \"Check a design in\n"
        << c << " Octave, MATLAB or Python\").\n"
        << c << " Run: "
        << (octave ? "octave-cli --no-gui FILE.m (MATLAB: run('FILE.m'); a name without '-')"
                   : "python3 FILE.py (Debian: apt-get install python3-scipy)")
        << "\n";
    report_detail::commentLines(
        out,
        "Every input, as the command line that designs it again: armtune-cli design " +
            designCommandLine(in) + " --format " + what,
        "    ", c);
    out << '\n';
    if (!octave) {
        out << "import math\nimport sys\n\nimport numpy as np\nimport scipy.linalg\n\n";
    }
    out << c << " The model the controllers are designed on (SI units; the real arm's fields only\n"
        << c << " change the simulated plant and do not enter).\n"
        << "m = " << literal(in.arm.mass) << end << "  " << c << " kg, rod mass\n"
        << "l = " << literal(in.arm.length) << end << "  " << c << " m, rod length\n"
        << "g = " << literal(in.arm.gravity) << end << "  " << c << " m/s^2\n"
        << "b = " << literal(in.arm.damping) << end << "  " << c << " N m s/rad, viscous damping\n"
        << "mp = " << literal(in.arm.payload) << end << "  " << c << " kg, payload at the tip\n"
        << "T = " << literal(in.period) << end << "  " << c << " s, sampling period\n"
        << "theta_r = " << literal(in.setpoint) << end << "  " << c << " rad, setpoint\n";
    if (in.linearization == Linearization::AtSetpoint) {
        out << "theta0 = theta_r" << end << "  " << c << " rad, linearized at the setpoint\n";
    } else {
        out << "theta0 = " << literal(in.theta0) << end << "  " << c
            << " rad, the operating point\n";
    }
    out << "q1 = " << literal(in.q1) << end << "  " << c << " Q = diag(q1, q2)\n"
        << "q2 = " << literal(in.q2) << end << '\n'
        << (octave ? "R = " : "r = ") << literal(in.r) << end << "  " << c << " the torque weight\n"
        << "N = " << in.horizon << end << "  " << c << " the finite horizon, samples\n"
        << "holding = '" << enumName(in.holdingTorque) << "'" << end << "  " << c
        << " the torque fed forward: linear-model or real-arm\n\n";

    out << c << " ArmTune's numbers, 17 significant digits.\n"
        << "at_A = " << matrixLiteral(lang, {{A(0, 0), A(0, 1)}, {A(1, 0), A(1, 1)}}) << end << '\n'
        << "at_B = " << matrixLiteral(lang, {{B(0)}, {B(1)}}) << end << '\n'
        << "at_u0 = " << literal(d.model.u0) << end << "  " << c << " N m\n"
        << "at_u_ss = " << literal(d.holdingTorque) << end << "  " << c << " N m\n"
        << "at_G = " << matrixLiteral(lang, {{G(0, 0), G(0, 1)}, {G(1, 0), G(1, 1)}}) << end << '\n'
        << "at_H = " << matrixLiteral(lang, {{H(0)}, {H(1)}}) << end << '\n'
        << "at_deadbeat_K = " << matrixLiteral(lang, row2(db.K)) << end << '\n'
        << "at_deadbeat_uff = " << literal(db.feedForward) << end << '\n'
        << "at_lqr_P = "
        << matrixLiteral(lang, {{lqr.P(0, 0), lqr.P(0, 1)}, {lqr.P(1, 0), lqr.P(1, 1)}}) << end
        << '\n'
        << "at_lqr_K = " << matrixLiteral(lang, row2(lqr.K)) << end << '\n'
        << "at_lqr_uff = " << literal(lqr.feedForward) << end << '\n'
        << "at_finite_K0 = " << matrixLiteral(lang, row2(fin.gains.front())) << end << '\n'
        << "at_finite_uff0 = " << literal(fin.feedForward.front()) << end << '\n';
    out << (octave ? kOctaveBody : kPythonBody);
    return out.str();
}

} // namespace

std::string octaveCheckScript(const Evaluation& e) {
    return checkScript(e, ScriptLanguage::Octave);
}

std::string pythonCheckScript(const Evaluation& e) {
    return checkScript(e, ScriptLanguage::Python);
}

} // namespace armtune
