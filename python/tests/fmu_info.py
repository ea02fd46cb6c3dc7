"""What the generic tests need to know about an FMU, read from its modelDescription only."""
from fmpy import read_model_description

from conftest import fmu_path


class Info:
    """Inputs, outputs and parameters of one FMU by causality and name."""

    def __init__(self, model_identifier):
        self.md = read_model_description(fmu_path(model_identifier))
        self.variables = self.md.modelVariables
        self.by_name = {v.name: v for v in self.variables}
        self.inputs = self._names("input")
        self.outputs = self._names("output")
        self.parameters = self._names("parameter")
        self.calculated = self._names("calculatedParameter")

    def _names(self, causality):
        return [v.name for v in self.variables if v.causality == causality and v.type == "Real"]

    def rate_of(self, height):
        """The input that is the rate of `height` (road.h -> road.h_dot), or None."""
        rate = height + "_dot"
        return rate if rate in self.inputs else None

    @property
    def heights(self):
        """Inputs that are not the rate of another input: the road heights (or slopes)."""
        rates = {self.rate_of(h) for h in self.inputs}
        return [n for n in self.inputs if n not in rates]

    @property
    def rates(self):
        return [self.rate_of(h) for h in self.heights if self.rate_of(h)]

    def dependencies(self, output):
        """Names of the inputs `output` depends on directly (ModelStructure)."""
        for unknown in self.md.outputs:
            if unknown.variable.name == output:
                return {d.name for d in (unknown.dependencies or [])}
        raise KeyError(output)

    def state_outputs(self):
        """Outputs with initial="exact": the states (displacements and velocities)."""
        return [n for n in self.outputs if self.by_name[n].initial == "exact"]
