function list = terrains(file)
%TERRAINS  Every terrain of the built-in library (or of a terrain file).
%   LIST = terratyre.terrains() is a cell array of terrain structs (see
%   terratyre.terrain), each with its values (SI: kc [N/m^(n+1)], c [Pa],
%   K [m], ...; phi [deg]), source and provenance; the
%   laws differ in the values they read, so the structs differ in fields.
%   LIST = terratyre.terrains(FILE) reads a terrain file instead.
%
%   Example:
%     list = terratyre.terrains();
%     names = cellfun(@(t) t.name, list, 'UniformOutput', false)
%
%   See also terratyre.terrain.
if nargin == 0
  list = terratyre_mex('terrains');
else
  list = terratyre_mex('terrains', file);
end
end
