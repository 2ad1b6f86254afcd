% The MATLAB/Octave interface's overhead against a plain C loop of the same
% contacts: 10 000 rigid contacts (LETE sand, stage 'return', slip 0.2) as
% one array call, and scalar calls, alternated with the C loop; medians.
% Run: octave-cli --eval "addpath([pwd '/build/matlab']); run('bench/octave_overhead.m')"
n = 10000;
z = 0.02 + 1e-6 * mod(0:n - 1, 1000)';
m = terratyre.model('return');
rounds = 15;
array_s = zeros(2 * rounds, 1);
c_s = zeros(2 * rounds, 1);
for k = 1:rounds  % C, array, array, C: each kind both first and second after the other
  c_s(2 * k - 1) = terratyre_mex('bench', n);
  for j = 0:1
    tic;
    r = terratyre.contact('LETE sand', 'sinkage', z, 'slip', 0.2, 'model', m);
    array_s(2 * k - j) = toc;
  end
  c_s(2 * k) = terratyre_mex('bench', n);
end
scalars = 2000;
scalar_s = zeros(rounds, 1);
for k = 1:rounds
  tic;
  for i = 1:scalars
    r = terratyre.contact('LETE sand', 'sinkage', 0.03, 'slip', 0.2, 'model', m);
  end
  scalar_s(k) = toc / scalars;
end
c_each = median(c_s) / n;
fprintf('C loop:      %.3f us per contact (median of %d runs of %d)\n', 1e6 * c_each, 2 * rounds, n);
fprintf('array call:  %.3f us per contact, %+.1f %% against the C loop\n', 1e6 * median(array_s) / n, ...
        100 * (median(array_s) / median(c_s) - 1));
fprintf('scalar call: %.2f us per call, %.2f us above one contact in C\n', 1e6 * median(scalar_s), ...
        1e6 * (median(scalar_s) - c_each));
