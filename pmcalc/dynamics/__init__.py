"""The motor on a drillstring: rotor, bit and string dynamics, stall and start-up under load.

- :mod:`.motors`: the report's motors as tables of torque and drawn flow against rotor angle, relative speed
  and differential pressure (the axial and rotary piston motors from their control-volume models), each held at
  its rating (:mod:`pmcalc.rating`), the relief pressure of the simulations;
- :mod:`.mudline`: the mud in the string's bore as a hydraulic transmission line (Korteweg's wave speed, the
  smooth-pipe friction with Trikha's unsteady part, the standpipe's compliance at its top, the motor at its bottom),
  stepped by characteristics, and its closed forms (the wave speed, the resonances, the steady loss);
- :mod:`.kernel`: the compiled time step (the string's nodes, the top drive, the rotor, the mud line);
- :mod:`.bit` and :mod:`.wall`: the bit on the rock and the string's friction on the wall;
- :mod:`.simulate`: :func:`drill` and its SI core, the run set up and made;
- :mod:`.record`: the :class:`Simulation` record, its named states (the stall, the touches at the rating) and the
  :class:`TableRangeWarning` of a motor that leaves its table;
- :mod:`.studies`: stick-slip maps on any ``concurrent.futures.Executor``, the steady state, the PDM's
  lateral excitation, the published stick-slip case.
"""

from .bit import Bit, bit, rock_strength
from .motors import MOTORS, MotorTable, motor
from .record import Simulation, TableRangeWarning, describe
from .simulate import drill, drill_si, mud_line
from .wall import Wall

__all__ = ["MOTORS", "Bit", "MotorTable", "Simulation", "TableRangeWarning", "Wall", "bit", "describe", "drill",
           "drill_si", "motor", "mud_line", "rock_strength"]
