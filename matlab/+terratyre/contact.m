function r = contact(terrain, varargin)
%CONTACT  Forces of a wheel at a given hub sinkage and slip.
%   R = terratyre.contact(TERRAIN, 'sinkage', Z, 'slip', I, 'slipAngle', BETA)
%   evaluates the contact of the wheel with the soil at hub sinkage Z [m],
%   slip I [-] (driving 1 - v/(r omega) in [0, 1], braking r omega/v - 1 in
%   [-1, 0]) and slip angle BETA [deg] (ISO 8855: from the heading to the
%   velocity, > 0 when the wheel moves to its left).  Angles are in degrees
%   at this interface, as on the command line.
%
%   TERRAIN is a library name ('LETE sand'; terratyre.terrains lists them)
%   or a struct from terratyre.terrain.  Optional name-value arguments:
%     'tyre'   a struct from terratyre.tyre (default: the report's tyre)
%     'model'  a struct from terratyre.model, or a stage name (default 'full')
%   Z, I and BETA are arrays that expand against each other as MATLAB's
%   arithmetic does (a column of sinkages against a row of slips gives a
%   matrix).  Names are case-insensitive; an unknown name is an error.
%
%   R is a struct of arrays of the expanded size, one field per column of
%   the CLI's CSV: load_N, slip, z0_m, soil_sinkage_m, W_N (vertical load),
%   DP_N (drawbar pull), M_Nm (driving torque), thrust_N, compaction_N,
%   efficiency, theta_f_deg, theta_r_deg, theta_m_deg, r_star_m,
%   deflection_m, contact_length_m, contact_area_m2, passes, evaluations,
%   max_load_N, Fy_N (lateral force, left positive), Mz_Nm, bulldozing_N,
%   slip_angle_deg, flags (cellstr), status (cellstr: 'ok').
%
%   Errors: terratyre:InputError (bad input, named), terratyre:ModelError.
%
%   Example:
%     r = terratyre.contact('LETE sand', 'sinkage', [0.02; 0.04], 'slip', 0:0.1:0.5);
%     plot(0:0.1:0.5, r.DP_N'); xlabel('slip [-]'); ylabel('drawbar pull [N]');
%
%   See also terratyre.sinkage, terratyre.terrain, terratyre.tyre, terratyre.model.
r = terratyre_mex('contact', terrain, varargin{:});
% the words by their codes: one shared string per word, not one per element
r.status = reshape(r.status_words(r.status + 1), size(r.status));
r.flags = reshape(r.flag_words(r.flags + 1), size(r.flags));
r = rmfield(r, {'status_words', 'flag_words'});
end
