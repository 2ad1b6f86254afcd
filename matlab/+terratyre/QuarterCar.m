classdef QuarterCar < handle
%QUARTERCAR  A scenario's quarter car, stepped from a MATLAB loop.
%   CAR = terratyre.QuarterCar() is the built-in default scenario's quarter
%   car; terratyre.QuarterCar(FILE) or (TEXT) another scenario's (as
%   terratyre.simulate takes it).  Example (co-simulation):
%     car = terratyre.QuarterCar();
%     for k = 1:100
%       car.setTorque(800);                 % drive torque [N m] from now on
%       status = car.step(0.01);            % advance 0.01 s: 'ok' or 'immobilised'
%       out = car.outputs();                % the simulate columns at the state
%     end
%     delete(car);                          % freed now (or when cleared)
%   outputs() has t_s, x_m, v_mps, omega_radps, slip, hub_sinkage_m, Fz_N,
%   Fx_N, My_Nm, ... (the columns of terratyre.simulate, scalars).  step
%   after an immobilised run is an error (terratyre:InputError).
%
%   See also terratyre.simulate.
  properties (SetAccess = private)
    handle = uint64(0);   % the gateway's number for this car
  end
  methods
    function obj = QuarterCar(scenario)
      if nargin == 0
        obj.handle = terratyre_mex('qc_new');
      else
        obj.handle = terratyre_mex('qc_new', scenario);
      end
    end
    function [status, message] = step(obj, dt)
      % STEP  Advance dt [s] with the scenario's integrator.
      [status, message] = terratyre_mex('qc_step', obj.handle, dt);
    end
    function out = outputs(obj)
      % OUTPUTS  The simulate columns at the current state (a struct of scalars).
      out = terratyre_mex('qc_outputs', obj.handle);
    end
    function setTorque(obj, torque)
      % SETTORQUE  A constant drive torque [N m] from now on.
      terratyre_mex('qc_set_torque', obj.handle, torque);
    end
    function t = time(obj)
      % TIME  The car's time [s].
      t = terratyre_mex('qc_time', obj.handle);
    end
    function delete(obj)
      if obj.handle ~= 0
        try
          terratyre_mex('qc_delete', obj.handle);
        catch
          % already freed with the MEX file (clear mex): nothing left to free
        end
        obj.handle = uint64(0);
      end
    end
  end
end
