% The MATLAB/Octave interface as a user drives it, run by octave-cli in CI
% (tests/octave_interface.sh sets the environment):
%  - every terrain's contact and load balance at 3 slips and 2 slip angles
%    equal to the Python package bit for bit (17 digits) and to the CLI's
%    printed digits; the default simulate run likewise;
%  - QuarterCar stepped from a loop equals simulate; fitted records;
%  - bad input: MATLAB errors with identifiers naming the argument;
%  - help texts show usage, units and an example.
% Environment: TT_MATLAB (the folder for addpath), TT_CLI, TT_REF (the
% reference CSVs), TT_TMP (a temporary folder), TT_SOURCE (the repository).
1;
function check(ok, what)
  global failures passes
  if ok
    passes = passes + 1;
  else
    failures = failures + 1;
    fprintf('FAIL: %s\n', what);
  end
end

function rows = read_csv(path)
  % rows.header (cellstr) and rows.cells (one cellstr per line); comments skipped
  fid = fopen(path, 'r');
  rows.header = {};
  rows.cells = {};
  while true
    line = fgetl(fid);
    if ~ischar(line), break; end
    if isempty(line) || line(1) == '#', continue; end
    quoted = regexp(line, '^"([^"]*)"(.*)$', 'tokens', 'once');
    if ~isempty(quoted)
      fields = [quoted(1), strsplit(quoted{2}(2:end), ',', 'CollapseDelimiters', false)];
    else
      fields = strsplit(line, ',', 'CollapseDelimiters', false);
    end
    if isempty(rows.header)
      rows.header = fields;
    else
      rows.cells{end + 1} = fields;
    end
  end
  fclose(fid);
end

function k = column(rows, name)
  k = find(strcmp(rows.header, name));
end

function text = printed(name, value)
  % the CLI's printf format of a contact column
  if any(strcmp(name, {'efficiency', 'deflection_m'}))
    text = sprintf('%.6g', value);
  elseif any(strcmp(name, {'theta_f_deg', 'theta_r_deg', 'theta_m_deg', 'contact_length_m', 'contact_area_m2'}))
    text = sprintf('%.8g', value);
  elseif any(strcmp(name, {'passes', 'evaluations'}))
    text = sprintf('%d', value);
  else
    text = sprintf('%.10g', value);
  end
  if isnan(value), text = ''; end
end

function expect_error(id, pattern, f)
  try
    f();
    check(false, sprintf('no error (wanted %s /%s/)', id, pattern));
  catch e
    check(strcmp(e.identifier, id) && ~isempty(regexp(e.message, pattern, 'once')), ...
          sprintf('error %s "%s" (wanted %s /%s/)', e.identifier, e.message, id, pattern));
  end
end

global failures passes
failures = 0;
passes = 0;
addpath(getenv('TT_MATLAB'));
cli = getenv('TT_CLI');
ref = getenv('TT_REF');
tmp = getenv('TT_TMP');
src = getenv('TT_SOURCE');

% --- every terrain against Python (exact) and the CLI (printed) ----------
slips = [-0.3, 0, 0.4];
angles = [0, 20];
py = read_csv(fullfile(ref, 'contact_reference.csv'));
numeric = py.header(7:end);
list = terratyre.terrains();
check(numel(list) == 23, sprintf('23 terrains, not %d', numel(list)));
for call = {'contact', 'sinkage'}
  call = call{1};
  if strcmp(call, 'contact')
    a = {'sinkage', 0.03}; cli_a = {'--sinkage', '0.03'};
  else
    a = {'load', 3000}; cli_a = {'--load', '3000'};
  end
  % contact rows from one sweep; the load balance from sinkage itself (a
  % sweep warm-starts it from the row before)
  if strcmp(call, 'contact')
    out = fullfile(tmp, 'contact.csv');
    status = system(sprintf('"%s" sweep --terrain all %s %s --slip -0.3,0,0.4 --slip-angle 0,20 -o "%s"', ...
                            cli, cli_a{:}, out));
    c = read_csv(out);
  else
    status = 0;
    c.cells = {};
    for t = 1:numel(list)
      for s = slips
        for b = angles
          out = fullfile(tmp, 'sinkage.csv');
          % exit status 1: an immobilised row (a status, as in MATLAB)
          rc = system(sprintf('"%s" sinkage --terrain "%s" %s %s --slip %.17g --slip-angle %.17g --csv -o "%s" 2> "%s"', ...
                              cli, list{t}.name, cli_a{:}, s, b, out, fullfile(tmp, 'err')));
          status = status + (rc > 1);
          one = read_csv(out);
          c.header = one.header;
          c.cells{end + 1} = one.cells{1};
        end
      end
    end
  end
  check(status == 0, ['the CLI rows of ' call]);
  compared = 0;
  exact = 0;
  for t = 1:numel(list)
    % one call per terrain: slips down the rows, slip angles across
    r = terratyre.(call)(list{t}, a{:}, 'slip', slips', 'slipAngle', angles);
    check(isequal(size(r.W_N), [3 2]), 'the result has the expanded size');
    for i = 1:3
      for j = 1:2
        key = {list{t}.name, call, sprintf('%.17g', slips(i)), sprintf('%.17g', angles(j))};
        for row = py.cells
          row = row{1};
          if strcmp(row{1}, key{1}) && strcmp(row{2}, call) && str2double(row{3}) == slips(i) && ...
             str2double(row{4}) == angles(j)
            same = strcmp(row{5}, r.status{i, j}) && strcmp(row{6}, r.flags{i, j});
            for k = 1:numel(numeric)
              v = r.(numeric{k})(i, j);
              same = same && isequaln(v, str2double(row{6 + k}));
            end
            check(same, sprintf('%s %s slip %g angle %g equals Python', key{1}, call, slips(i), angles(j)));
            exact = exact + same;
          end
        end
        for row = c.cells
          row = row{1};
          if strcmp(row{1}, key{1}) && str2double(row{column(c, 'slip')}) == slips(i) && ...
             str2double(row{column(c, 'slip_angle_deg')}) == angles(j)
            same = strcmp(row{column(c, 'status')}, r.status{i, j}) && strcmp(row{column(c, 'flags')}, r.flags{i, j});
            for k = 1:numel(c.header)
              name = c.header{k};
              if any(strcmp(name, {'terrain', 'stage', 'status', 'flags'})), continue; end
              same = same && strcmp(printed(name, r.(name)(i, j)), row{k});
              if ~same
                fprintf('  %s %s: %s vs CLI %s\n', key{1}, name, printed(name, r.(name)(i, j)), row{k});
                break;
              end
            end
            check(same, sprintf('%s %s slip %g angle %g equals the CLI', key{1}, call, slips(i), angles(j)));
            compared = compared + 1;
          end
        end
      end
    end
  end
  check(compared == 23 * 6 && exact == 23 * 6, sprintf('%s: %d rows against the CLI, %d exact against Python', ...
        call, compared, exact));
  fprintf('%s: %d rows equal the CLI, %d equal Python bit for bit\n', call, compared, exact);
end

% --- simulate: the default run ----------------------------------------------
sim = terratyre.simulate();
pys = read_csv(fullfile(ref, 'simulate_reference.csv'));
same = strcmp(sim.status, 'ok') && numel(sim.t_s) == numel(pys.cells);
for k = 1:numel(pys.header)
  col = cellfun(@(row) str2double(row{k}), pys.cells)';
  same = same && isequal(sim.(pys.header{k}), col);
end
check(same, 'the default simulate run equals Python bit for bit');
status = system(sprintf('"%s" simulate -o "%s"', cli, fullfile(tmp, 'sim.csv')));
cs = read_csv(fullfile(tmp, 'sim.csv'));
same = status == 0 && numel(cs.cells) == numel(sim.t_s);
for i = [1, 2, 500, numel(cs.cells)]
  for k = 1:numel(cs.header)
    format = '%.10g';  % the CLI's: slip and the angles %.8g, the efficiency %.6g
    if any(strcmp(cs.header{k}, {'slip', 'theta_f_deg', 'theta_r_deg'})), format = '%.8g'; end
    if strcmp(cs.header{k}, 'efficiency'), format = '%.6g'; end
    same = same && strcmp(sprintf(format, sim.(cs.header{k})(i)), cs.cells{i}{k});
    if ~same
      fprintf('  simulate row %d %s: %s vs CLI %s\n', i, cs.header{k}, sprintf(format, sim.(cs.header{k})(i)), cs.cells{i}{k});
      break;
    end
  end
end
check(same, 'the default simulate run equals the CLI');

% --- QuarterCar from a loop --------------------------------------------------
car = terratyre.QuarterCar();
for k = 1:100
  st = car.step(0.01);
end
o = car.outputs();
check(strcmp(st, 'ok') && abs(o.t_s - 1) < 1e-12, 'QuarterCar steps to 1 s');
check(abs(o.v_mps - sim.v_mps(101)) < 1e-6 * abs(sim.v_mps(101)), ...
      sprintf('QuarterCar at 1 s: v %.9g, simulate %.9g', o.v_mps, sim.v_mps(101)));
car.setTorque(0);
car.step(0.5);
check(car.outputs().torque_Nm == 0, 'setTorque takes effect');
handle = car.handle;
delete(car);
expect_error('terratyre:InputError', 'has been deleted', @() terratyre_mex('qc_step', handle, 0.01));
lane = fullfile(src, 'examples', 'lane_change.toml');
expect_error('terratyre:InputError', 'single_track', @() terratyre.QuarterCar(lane));
st = terratyre.simulate(lane);
check(strcmp(st.status, 'ok') && isfield(st, 'Y_m') && abs(st.Y_m(end)) > 0.5, 'simulate runs the single-track vehicle');
txt = terratyre.simulate(sprintf('[run]\nend_time = 0.2\n'));
check(abs(txt.t_s(end) - 0.2) < 1e-12, 'simulate takes scenario text');

% --- objects -------------------------------------------------------------------
t = terratyre.terrain('lete_sand');
check(strcmp(t.name, 'LETE sand') && abs(t.phi - 31.1) < 1e-12 && strcmp(t.provenance.gamma, 'assumed'), 'terrain by name');
t2 = t; t2.phi = 35;
r1 = terratyre.contact(t, 'sinkage', 0.05); r2 = terratyre.contact(t2, 'sinkage', 0.05);
r3 = terratyre.contact('LETE sand', 'sinkage', 0.05);
check(r1.W_N == r3.W_N && r2.W_N ~= r1.W_N, 'a changed value is used, an unchanged one is exact');
dry = terratyre.terrain('Dry sand');
own = struct('law', 'bekker');
for key = {'n', 'kc', 'kphi', 'c', 'phi', 'K', 'k0', 'Au', 'c1', 'c2'}
  own.(key{1}) = dry.(key{1});
end
own = terratyre.terrain(own);
a = terratyre.contact(own, 'sinkage', 0.05, 'model', 'return');
b = terratyre.contact(dry, 'sinkage', 0.05, 'model', 'return');
check(abs(a.W_N - b.W_N) < 1e-9 * b.W_N, sprintf('a struct of Dry sand values: W %.12g vs %.12g', a.W_N, b.W_N));
m = terratyre.model('wong-reece', 'lambda', 0.9);
check(strcmp(m.exit, 'lambda') && m.lambda == 0.9, 'a setting implies its switch');
w = terratyre.tyre('radius', 0.058, 'width', 0.05, 'lug_height', 0);
check(w.radius == 0.058 && w.stiffness == 350000, 'tyre with defaults');
record = fullfile(tmp, 'fitted.toml');
status = system(sprintf(['"%s" fit --data "%s/data/measured/single_wheel_smooth_sand.csv" --terrain-file ' ...
    '"%s/data/measured/smooth_sand_start.toml" --terrain "Smooth sand hand-tuned" --tyre radius=0.058 ' ...
    '--tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1 --fit kphi,c -o "%s" > "%s/fit.log"'], ...
    cli, src, src, record, tmp));
[ft, fw, fm] = terratyre.fitted(record);
fr = terratyre.sinkage(ft, 'load', 20, 'slip', 0.3, 'tyre', fw, 'model', fm);
system(sprintf('"%s" sinkage --fitted "%s" --load 20 --slip 0.3 --csv -o "%s"', cli, record, fullfile(tmp, 'f.csv')));
fc = read_csv(fullfile(tmp, 'f.csv'));
check(status == 0 && strcmp(ft.provenance.kphi, 'fitted') && strcmp(fm.stage, 'wong-reece') && ...
      strcmp(printed('z0_m', fr.z0_m), fc.cells{1}{column(fc, 'z0_m')}), 'fitted record as the CLI''s --fitted');
d = terratyre.distribution('LETE sand', 'sinkage', 0.05, 'slip', 0.2, 'points', 91);
check(numel(d.theta_deg) == 91 && max(d.pressure_Pa) > 0 && d.forces.W_N > 0, 'distribution');
g = terratyre.gradeability('LETE sand', 'weight', 5493.6);
system(sprintf('"%s" gradeability -o "%s"', cli, fullfile(tmp, 'g.csv')));
gc = read_csv(fullfile(tmp, 'g.csv'));
check(strcmp(sprintf('%.10g', g.slope_deg), gc.cells{1}{column(gc, 'slope_deg')}), 'gradeability equals the CLI');
imm = terratyre.sinkage('LETE sand', 'load', 1e6);
check(strcmp(imm.status{1}, 'immobilised') && isnan(imm.z0_m), 'immobilised is a status with NaN, not an error');

% --- bad input: errors naming the argument and what is allowed ----------------
E = 'terratyre:InputError';
bad = {
  'unknown argument .sinkge.', @() terratyre.contact('LETE sand', 'sinkge', 0.05)
  'unknown argument .Slip_Angle.', @() terratyre.contact('LETE sand', 'sinkage', 0.05, 'Slip_Angle', 3)
  'needs .sinkage.', @() terratyre.contact('LETE sand', 'slip', 0.1)
  'takes .load., not .sinkage.', @() terratyre.sinkage('LETE sand', 'sinkage', 0.05, 'load', 3000)
  'unknown terrain .Moon dust.', @() terratyre.contact('Moon dust', 'sinkage', 0.05)
  'sinkage must be a real double array', @() terratyre.contact('LETE sand', 'sinkage', '0.05')
  'element 2: sinkage = nan', @() terratyre.contact('LETE sand', 'sinkage', [0.05 NaN])
  'slip = inf', @() terratyre.contact('LETE sand', 'sinkage', 0.05, 'slip', Inf)
  'do not expand together \(dimension 2: 3 and 2\)', @() terratyre.contact('LETE sand', 'sinkage', [1 2 3] / 100, 'slip', [0 0.1])
  'slipAngle = 90 deg is outside \[-89.9, 89.9\] deg', @() terratyre.contact('LETE sand', 'sinkage', 0.05, 'slipAngle', 90)
  'come in pairs', @() terratyre.contact('LETE sand', 'sinkage')
  'is given twice', @() terratyre.contact('LETE sand', 'sinkage', 0.05, 'SLIP', 0, 'slip', 0.1)
  'tyre.radius', @() terratyre.tyre('radius', -1)
  'unknown argument .diameter.', @() terratyre.tyre('diameter', 1)
  'model.exit .sideways. is not allowed \(allowed: .none.', @() terratyre.model('full', 'exit', 'sideways')
  'unknown model stage .fast.', @() terratyre.model('fast')
  'model.tread must be true or false', @() terratyre.model('full', 'tread', 2)
  'terrain has no value .kphii.', @() terratyre.terrain(struct('law', 'bekker', 'kphii', 1))
  'terrain.law .clay. is not a pressure law', @() terratyre.terrain(struct('law', 'clay'))
  'the bekker law needs kphi', @() terratyre.terrain(struct('law', 'bekker', 'n', 1, 'kc', 0, 'c', 0, 'phi', 30, 'K', 0.01))
  'terrain.phi', @() terratyre.terrain(struct('law', 'bekker', 'n', 1, 'kc', 0, 'kphi', 1e6, 'c', 0, 'phi', 95, 'K', 0.01))
  'tyre must be a struct', @() terratyre.contact('LETE sand', 'sinkage', 0.05, 'tyre', 3)
  'points = 1.5 must be a whole number', @() terratyre.distribution('LETE sand', 'sinkage', 0.05, 'points', 1.5)
  'weight', @() terratyre.gradeability('LETE sand', 'weight', [1 2])
  'a fitted record holds one', @() terratyre.fitted(fullfile(src, 'data', 'measured', 'smooth_sand_start.toml'))
  'dt = -1 s must be in', @() terratyre.QuarterCar().step(-1)
  'no.such.toml', @() terratyre.simulate('no/such.toml')
};
for k = 1:size(bad, 1)
  expect_error(E, bad{k, 1}, bad{k, 2});
end
fprintf('%d bad-input cases\n', size(bad, 1));

% --- help texts -------------------------------------------------------------------
for f = {'contact', 'sinkage', 'distribution', 'gradeability', 'simulate', 'terrain', 'terrains', 'tyre', ...
         'model', 'fitted', 'QuarterCar'}
  text = evalc(['help terratyre.' f{1}]);
  check(~isempty(strfind(text, 'Example')) && ~isempty(regexp(text, '\[(m|N|deg|s|N m|-)\]', 'once')), ...
        ['help terratyre.' f{1} ' shows units and an example']);
end

fprintf('%d passed, %d failed\n', passes, failures);
if failures > 0
  exit(1);
end
