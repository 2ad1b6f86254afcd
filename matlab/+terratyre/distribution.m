function r = distribution(terrain, varargin)
%DISTRIBUTION  Normal and shear stress around the rim.
%   R = terratyre.distribution(TERRAIN, 'sinkage', Z, 'slip', I, 'points', N)
%   samples the stresses on the rim at N angles (default 181) for hub
%   sinkage Z [m] and slip I [-]; 'slipAngle' BETA [deg], 'tyre' and
%   'model' as in terratyre.contact.  Scalars only.
%
%   R has column vectors theta_deg (from bottom dead centre, forward
%   positive), radius_m, depth_m, pressure_Pa, shear_Pa, lug_pressure_Pa,
%   lug_shear_Pa, lateral_shear_Pa, lug_lateral_shear_Pa, and forces: the
%   contact's row (the fields of terratyre.contact, scalars).
%
%   Example (the report's Figure 2-3):
%     r = terratyre.distribution('LETE sand', 'sinkage', 0.05, 'slip', 0.2, 'model', 'wong-reece');
%     plot(r.theta_deg, r.pressure_Pa / 1e3, r.theta_deg, r.shear_Pa / 1e3);
%     xlabel('\theta [deg]'); ylabel('stress [kPa]'); legend('normal', 'shear');
%
%   See also terratyre.contact.
r = terratyre_mex('distribution', terrain, varargin{:});
end
