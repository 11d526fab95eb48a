"""The FMI 3.0 modelDescription that `kingpin describe --fmi 3` writes from the same variable table as
the FMI 2.0 one: valid against the standard's schema (as FMPy ships it) and FMPy's own checks, and
the same model as the 2.0 description, variable by variable, read by FMPy on both sides."""
import os
import pathlib
import subprocess

import fmpy
from fmpy.model_description import read_model_description
from lxml import etree

# FMI 2.0 base type -> FMI 3.0 element.
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String",
         "Enumeration": "Enumeration"}


def describe(kingpin_bin, version, tmp_path):
    path = tmp_path / f"md{version}.xml"
    xml = subprocess.run([kingpin_bin, "describe", "--fmi", str(version)], check=True,
                         capture_output=True).stdout
    path.write_bytes(xml)
    return path


def test_the_fmi3_description_is_valid_against_the_standard_schema(kingpin_bin, tmp_path):
    path = describe(kingpin_bin, 3, tmp_path)
    xsd = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"
    schema = etree.XMLSchema(file=str(xsd))
    valid = schema.validate(etree.parse(str(path)))
    assert valid, [f"line {e.line}: {e.message}" for e in list(schema.error_log)[:10]]
    # FMPy's own rules on top of the schema (unique names, one independent variable, units...).
    md = read_model_description(str(path), validate=True)
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "kingpin"


def test_the_fmi3_description_is_the_fmi2_model_variable_by_variable(kingpin_bin, tmp_path):
    two = read_model_description(str(describe(kingpin_bin, 2, tmp_path)), validate=True)
    three = read_model_description(str(describe(kingpin_bin, 3, tmp_path)), validate=True)
    assert three.instantiationToken == two.guid
    assert [v.name for v in three.modelVariables] == [v.name for v in two.modelVariables]
    references = [v.valueReference for v in three.modelVariables]
    assert len(set(references)) == len(references), "3.0 value references are unique"
    checked = 0
    for a, b in zip(two.modelVariables, three.modelVariables):
        assert TYPES[a.type] == b.type, a.name
        assert (a.causality, a.variability, a.initial) == (b.causality, b.variability, b.initial), a.name
        assert a.unit == b.unit and a.displayUnit == b.displayUnit, a.name
        for attribute in ("start", "min", "max"):
            x, y = getattr(a, attribute), getattr(b, attribute)
            if a.type == "Real" and x is not None:
                assert float(x) == float(y), (a.name, attribute, x, y)
            elif x is not None:
                assert str(x) == str(y), (a.name, attribute, x, y)
            else:
                assert y is None, (a.name, attribute, y)
        if a.type == "Enumeration":
            assert a.declaredType.name == b.declaredType.name, a.name
            assert [(i.name, int(i.value)) for i in a.declaredType.items] == \
                [(i.name, int(i.value)) for i in b.declaredType.items], a.name
        checked += 1
    assert checked == len(two.modelVariables) > 200
    assert [u.variable.name for u in three.outputs] == [u.variable.name for u in two.outputs]
    assert [u.name for u in three.unitDefinitions] == [u.name for u in two.unitDefinitions]
    assert (three.defaultExperiment.stopTime, three.defaultExperiment.stepSize) == \
        (two.defaultExperiment.stopTime, two.defaultExperiment.stepSize)


def test_the_fmi3_description_names_no_fmi2_function(kingpin_bin, tmp_path):
    # Every description (the model's, its variables', its log categories') holds for the standard
    # it is read under: the 3.0 file says nothing of fmi2SetupExperiment or fmi2DoStep.
    tree = etree.parse(str(describe(kingpin_bin, 3, tmp_path)))
    descriptions = [e.get("description") for e in tree.iter() if e.get("description")]
    assert len(descriptions) > 100
    assert [d for d in descriptions if "fmi2" in d] == []
