function m = model(varargin)
%MODEL  A model stage with switches and settings.
%   M = terratyre.model(STAGE, NAME, VALUE, ...) is the report's stage
%   STAGE ('front', 'return', 'wong-reece', 'tread', 'full'; default
%   'full') with switches changed by name: pressure, exit, theta_m,
%   base_shear, braking, math, lateral_shear, bulldozing (text), tread,
%   pneumatic (true/false); and numeric settings: lambda [-],
%   pneumatic_passes, pneumatic_tol [-], pneumatic_max_passes, nodes,
%   sinkage_limit [-, fraction of r], sinkage_tol [-], exit_angle [deg],
%   max_stress_angle [deg].  A setting implies its switch when the switch
%   is not given ('lambda' gives exit 'lambda'), as on the command line; a
%   combination the library would not read is an error naming it.
%
%   Example:
%     m = terratyre.model('wong-reece', 'exit', 'lambda', 'lambda', 0.9);
%     r = terratyre.contact('LETE sand', 'sinkage', 0.05, 'model', m);
%
%   See also terratyre.tyre, terratyre.contact.
m = terratyre_mex('model', varargin{:});
end
