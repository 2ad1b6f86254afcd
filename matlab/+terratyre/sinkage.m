function r = sinkage(terrain, varargin)
%SINKAGE  The hub sinkage that carries a load, and the forces there.
%   R = terratyre.sinkage(TERRAIN, 'load', W, 'slip', I, 'slipAngle', BETA)
%   solves for the smallest hub sinkage whose vertical force equals the
%   load W [N] at slip I [-] and slip angle BETA [deg] (degrees at this
%   interface), and returns the forces there.
%
%   TERRAIN is a library name or a struct from terratyre.terrain; optional
%   'tyre' (terratyre.tyre) and 'model' (terratyre.model or a stage name).
%   W, I and BETA expand against each other as MATLAB's arithmetic does.
%
%   R has the fields of terratyre.contact (z0_m is the answer; load_N the
%   load asked; evaluations the contact evaluations used).  A load the
%   wheel cannot carry within the sinkage limit is status 'immobilised'
%   with NaN where a value does not exist; it is not an error.
%
%   Example:
%     r = terratyre.sinkage('LETE sand', 'load', 5000, 'slip', (0:0.1:0.9)');
%     plot(0:0.1:0.9, r.z0_m * 1000); xlabel('slip [-]'); ylabel('sinkage [mm]');
%
%   See also terratyre.contact, terratyre.gradeability.
r = terratyre_mex('sinkage', terrain, varargin{:});
% the words by their codes: one shared string per word, not one per element
r.status = reshape(r.status_words(r.status + 1), size(r.status));
r.flags = reshape(r.flag_words(r.flags + 1), size(r.flags));
r = rmfield(r, {'status_words', 'flag_words'});
end
