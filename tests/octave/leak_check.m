% The gateway's own allocations under LeakSanitizer (tests/octave_interface.sh):
% every kind of call, errors included, three times, with a "clear mex" (its
% state freed, then loaded again) between; the MEX file stays loaded at
% the end so that LeakSanitizer can name its frames.
addpath(getenv('TT_MATLAB'));
for k = 1:3
  r = terratyre.contact('LETE sand', 'sinkage', [0.02; 0.04], 'slip', [0 0.3], 'slipAngle', 10);
  r = terratyre.sinkage(terratyre.terrain('Dry sand'), 'load', 3000, 'model', terratyre.model('wong-reece'));
  d = terratyre.distribution('LETE sand', 'sinkage', 0.05, 'points', 31);
  g = terratyre.gradeability('LETE sand', 'weight', 3000, 'model', 'return');
  s = terratyre.simulate(sprintf('[run]\nend_time = 0.05\n'));
  car = terratyre.QuarterCar(sprintf('[run]\nend_time = 1\n'));
  car.step(0.02); o = car.outputs(); delete(car);
  kept = terratyre.QuarterCar();  % freed by clear mex (k = 1) or held at the end
  w = terratyre.tyre('radius', 0.3);
  list = terratyre.terrains();
  for bad = {@() terratyre.contact('LETE sand', 'sinkage', [0.1 NaN]), @() terratyre.contact('Moon', 'sinkage', 1), ...
             @() terratyre.simulate('[torque]\nkind = "series"\n'), @() terratyre.model('full', 'exit', 'x'), ...
             @() terratyre.fitted(getenv('TT_MATLAB')), @() terratyre.contact('LETE sand', 'sinkage', 0.1, 'slip', 5)}
    try
      bad{1}();
    catch
    end
  end
  if k == 1
    clear kept car
    clear mex
  end
end
disp('leak check run done');
