"""The control-volume model of the axial motor (paper sec. 5, eqs. 16-25), as a package whose files show
the physics.

- :mod:`.drive`: what a chamber drive gives the solve (:class:`~.drive.ChamberDrive`, a Protocol): its cam,
  swept area, moving mass, friction, displacement, ports and the force on the cam;
- :mod:`.model`: the motor of any drive (:class:`ChamberMotor`), the axial one (:class:`MotorModel`: chambers
  and geometry from the module, one source of the bore) and a third drive's (:class:`~.model.DriveMotor`), the
  operating point (water from IAPWS), and the right-hand side of eq. (24) with its Jacobian;
- :mod:`.rotary`: the rotary module's drive and chambers (:class:`~.rotary.RotaryDrive`,
  :class:`~.rotary.RotaryChambers`) and its motor (:class:`~.rotary.RotaryMotorModel`, built from chapter 6's
  module of :mod:`pmcalc.rotary`);
- :mod:`.ports`: the rotary valves' timing (one object for arrays, the solver and the quadrature);
- :mod:`.gaps`: leakage past the piston and along the gland, laminar to turbulent, with the piston's drag;
- :mod:`.stiffness`: the chamber's effective bulk modulus at its own pressure: liquid (Murnaghan), free gas
  and vapour (cavitation), the liner's compliance;
- :mod:`.solver`: the implicit integrator and the periodic steady state;
- :mod:`.results`: a solved point (:class:`Run`): means by quadrature, arrays, regime, balances;
- :mod:`.studies`: operating maps on any ``concurrent.futures.Executor``, convergence, valves, gaps.

Identical modules on one rotor at constant speed, phased by beta / modules and fed from the same supply and
exhaust, are phase-shifted copies of one module: the model solves one module and shifts it.
"""

from .drive import ChamberDrive
from .gaps import Gap
from .model import ChamberMotor, DriveMotor, MotorModel, MotorSI, OperatingPoint, design
from .ports import PortTiming
from .results import CAVITY_FLAG, Run, ValidityWarning, evaluate, instantaneous_si
from .rotary import RotaryMotorModel
from .solver import SmallRadau, SolverError
from .stiffness import ChamberFluid, liner_stiffness_si
from .studies import StudyRow, angle_map, convergence, gap_study, operating_map, recommended_valves, valve_study

__all__ = ["CAVITY_FLAG", "ChamberDrive", "ChamberFluid", "ChamberMotor", "DriveMotor", "Gap", "MotorModel",
           "MotorSI", "OperatingPoint", "PortTiming", "RotaryMotorModel", "Run", "SmallRadau", "SolverError",
           "StudyRow", "angle_map", "convergence", "design",
           "evaluate", "gap_study", "instantaneous_si", "liner_stiffness_si", "operating_map", "recommended_valves",
           "valve_study", "ValidityWarning"]
