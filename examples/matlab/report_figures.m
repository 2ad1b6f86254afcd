% The report's Figures 2-3 (vertical load and drawbar pull against slip,
% with and without elastic return) and 13 (the quarter car's speed under a
% constant torque), computed with the +terratyre interface and drawn with
% MATLAB's plotting commands.  Runs headless in Octave or MATLAB:
%   octave-cli --eval "addpath('build/matlab'); report_figures('out')"
% (build/matlab is where the build puts the interface; the set-up prints it).
function report_figures(out_dir)
if nargin < 1
  out_dir = '.';
end
if ~exist(out_dir, 'dir')
  mkdir(out_dir);
end
set(0, 'defaultfigurevisible', 'off');

% Figures 2 and 3: LETE sand, the report's tyre at 0.05 m hub sinkage
slip = (0:0.01:0.9)';
front = terratyre.contact('LETE sand', 'sinkage', 0.05, 'slip', slip, 'model', 'front');
back = terratyre.contact('LETE sand', 'sinkage', 0.05, 'slip', slip, 'model', 'return');
fig = figure('position', [0 0 900 360]);
subplot(1, 2, 1);
plot(slip, front.W_N / 1e3, '-', slip, back.W_N / 1e3, '--', 'linewidth', 1.5);
xlabel('slip [-]'); ylabel('vertical load W [kN]');
title('Figure 2: vertical load'); legend('without return', 'with return', 'location', 'southeast'); grid on;
subplot(1, 2, 2);
plot(slip, front.DP_N / 1e3, '-', slip, back.DP_N / 1e3, '--', 'linewidth', 1.5);
xlabel('slip [-]'); ylabel('drawbar pull DP [kN]');
title('Figure 3: drawbar pull'); legend('without return', 'with return', 'location', 'southeast'); grid on;
print(fig, fullfile(out_dir, 'report_figures_2_3.png'), '-dpng', '-r100');
close(fig);

% Figure 13: the default scenario (the report's quarter car, 1000 N m)
run = terratyre.simulate();
fig = figure('position', [0 0 600 360]);
plot(run.t_s, run.v_mps, '-', run.t_s, run.omega_radps * 0.4, '--', 'linewidth', 1.5);
xlabel('time t [s]'); ylabel('speed [m/s]');
title('Figure 13: speed under a constant torque of 1000 N m');
legend('vehicle speed v', 'rim speed r \omega', 'location', 'northwest'); grid on;
print(fig, fullfile(out_dir, 'report_figure_13.png'), '-dpng', '-r100');
close(fig);
fprintf('wrote %s and %s\n', fullfile(out_dir, 'report_figures_2_3.png'), fullfile(out_dir, 'report_figure_13.png'));
end
