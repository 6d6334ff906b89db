"""aerotrim: static stability and trim of conventional aircraft, from TOML aircraft files.

>>> import aerotrim
>>> ac = aerotrim.load_aircraft("twin")
>>> r = aerotrim.trim(ac)
>>> round(float(r.alpha_B), 4)
0.0805
"""

from .analyses.trim import trim
from .loader import load_aircraft, loads_aircraft
from .model import Aircraft
from .result import Quantity, Result

__version__ = "0.1.0"

__all__ = ["Aircraft", "Quantity", "Result", "load_aircraft", "loads_aircraft", "trim",
           "__version__"]
