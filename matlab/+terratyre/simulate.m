function r = simulate(scenario)
%SIMULATE  Run a scenario: the quarter car (or single-track vehicle) over time.
%   R = terratyre.simulate() runs the built-in default scenario (the
%   report's quarter car, 1000 N m on LETE sand for 10 s).
%   R = terratyre.simulate(FILE) runs a scenario file (TOML, as the CLI's
%   `terratyre simulate FILE`); R = terratyre.simulate(TEXT) runs scenario
%   text (anything with a newline or a '[' is taken as text).
%
%   R is a struct of column vectors named as the CLI's CSV columns (t_s,
%   x_m, v_mps, omega_radps, slip, hub_sinkage_m, Fz_N [N], Fx_N [N], My_Nm
%   [N m], theta_f_deg, ... for the quarter car), plus status ('ok',
%   'immobilised': not an error), message and evaluations.
%
%   Example:
%     r = terratyre.simulate();
%     plot(r.t_s, r.v_mps); xlabel('t [s]'); ylabel('speed [m/s]');
%
%   See also terratyre.QuarterCar.
if nargin == 0
  r = terratyre_mex('simulate');
else
  r = terratyre_mex('simulate', scenario);
end
end
