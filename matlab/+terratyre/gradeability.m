function r = gradeability(terrain, varargin)
%GRADEABILITY  The steepest slope the wheel climbs at steady speed.
%   R = terratyre.gradeability(TERRAIN, 'weight', W, 'slipMax', IMAX)
%   finds the steepest slope on which the largest drawbar pull over slip in
%   [0, IMAX] (default 0.9) balances the downhill part of the weight W [N].
%   'tyre' and 'model' as in terratyre.contact.  Scalars only.
%
%   R has the CLI's columns: weight_N, status, slope_deg, grade_pct, slip,
%   normal_load_N, DP_N, z0_m, level_DP_N, level_slip, level_DP_over_W,
%   evaluations.
%
%   Example:
%     g = terratyre.gradeability('LETE sand', 'weight', 5000);
%     fprintf('%.1f deg\n', g.slope_deg);
%
%   See also terratyre.sinkage.
r = terratyre_mex('gradeability', terrain, varargin{:});
end
