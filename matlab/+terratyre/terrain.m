function t = terrain(name, file)
%TERRAIN  A terrain of the library, or one of your own values.
%   T = terratyre.terrain(NAME) is the built-in library's terrain NAME
%   (case, spaces, '-' and '_' ignored); T = terratyre.terrain(NAME, FILE)
%   reads it from a terrain file (TOML, as the CLI's --terrain-file).
%   T = terratyre.terrain(S) checks a struct of values: S.law ('bekker',
%   'bekker-slip', 'reece', ...) and the values the law reads.
%
%   T has name, law, source, the values in SI except the friction angle
%   phi in degrees (n [-], kc [N/m^(n+1)], kphi [N/m^(n+2)], gamma [N/m^3],
%   c [Pa], phi [deg], K [m], k0 [-], Au [N/m^3], c1 [-], c2 [-], Ky [m],
%   ...), provenance (measured, assumed, override, not given, fitted) and
%   angles_rad (phi in radians exactly, so that T reproduces the CLI bit
%   for bit; change phi and the degrees are used).  Change a value with
%   T.kphi = 6e6 and pass T to any call.
%
%   Example:
%     t = terratyre.terrain('LETE sand'); t.c = 2000;
%     r = terratyre.sinkage(t, 'load', 5000, 'slip', 0.2);
%
%   See also terratyre.terrains, terratyre.fitted.
if nargin == 1
  t = terratyre_mex('terrain', name);
else
  t = terratyre_mex('terrain', name, file);
end
end
