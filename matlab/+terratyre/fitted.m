function [terrain, tyre, model] = fitted(file)
%FITTED  The terrain, tyre and model of a fitted record.
%   [TERRAIN, TYRE, MODEL] = terratyre.fitted(FILE) reads a record written
%   by `terratyre fit -o FILE`: the fitted terrain (provenance 'fitted' for
%   the fitted values) and the tyre and model the fit's wheel rows were
%   predicted with, so that a prediction repeats the fit's set-up exactly
%   (the CLI's --fitted FILE).  The structs are those of terratyre.terrain,
%   terratyre.tyre and terratyre.model (SI: radius [m], kphi
%   [N/m^(n+2)], ...; angles [deg]).  A plain terrain file is refused.
%
%   Example:
%     [t, w, m] = terratyre.fitted('calibration/fitted.toml');
%     r = terratyre.sinkage(t, 'load', 20, 'slip', 0.3, 'tyre', w, 'model', m);
%
%   See also terratyre.terrain.
parts = terratyre_mex('fitted', file);
[terrain, tyre, model] = parts{:};
end
