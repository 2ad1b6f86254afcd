function build_mex(build_dir)
%BUILD_MEX  Build the terratyre MEX gateway with MATLAB's mex.
%   build_mex(BUILD_DIR) compiles matlab/mex/*.c against BUILD_DIR's
%   libterratyre.a (cmake -S . -B build; cmake --build build) into
%   BUILD_DIR/matlab beside a copy of +terratyre, the folder to addpath.
%   Octave users need not run it: the CMake build does the same with
%   mkoctfile --mex.  The gateway uses only the documented MEX API (the
%   separate-complex API, the default of mex); see docs/matlab.md for what
%   was tested where.
if nargin < 1
  build_dir = fullfile(fileparts(mfilename('fullpath')), '..', 'build');
end
here = fileparts(mfilename('fullpath'));
root = fullfile(here, '..');
out = fullfile(build_dir, 'matlab');
if ~exist(out, 'dir')
  mkdir(out);
end
sources = dir(fullfile(here, 'mex', '*.c'));
files = cellfun(@(name) fullfile(here, 'mex', name), {sources.name}, 'UniformOutput', false);
mex('-outdir', out, '-output', 'terratyre_mex', ['-I' fullfile(root, 'include')], ...
    ['-I' fullfile(build_dir, 'include')], 'CFLAGS=$CFLAGS -std=c11 -Wall -Wextra', files{:}, ...
    fullfile(build_dir, 'libterratyre.a'), '-lm');
copyfile(fullfile(here, '+terratyre'), fullfile(out, '+terratyre'));
fprintf('built %s: addpath(''%s'')\n', fullfile(out, 'terratyre_mex'), out);
end
