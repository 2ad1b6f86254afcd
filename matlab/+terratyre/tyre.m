function t = tyre(varargin)
%TYRE  The tyre: the report's values with name-value changes.
%   T = terratyre.tyre('radius', R, 'width', B, ...) with radius [m], width
%   [m], lug_height [m], lug_fraction [-], lug_friction [-] and stiffness
%   [N/m] (the pneumatic stage's vertical stiffness).  The defaults are the
%   report's tyre: r 0.4 m, b 0.3 m, t 0.03 m, a 0.4, mu 0.5, 350 kN/m.
%
%   Example (the smooth testbed wheel of the measured data):
%     w = terratyre.tyre('radius', 0.058, 'width', 0.05, 'lug_height', 0);
%
%   See also terratyre.model, terratyre.contact.
t = terratyre_mex('tyre', varargin{:});
end
