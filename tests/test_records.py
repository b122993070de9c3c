"""Records files (softjump.records): the format loads, and every bad case names file, id, field."""

from __future__ import annotations

import json
import math

import pytest

from softjump import records as rec
from softjump.records import RecordError, load_records, records_sha256

GOOD = {
    "id": "jumper/quasi_static_snap",
    "quantity": "snap_pressure_pa",
    "value": 28000.0,
    "tolerance": {"relative": 0.05, "by": "ours", "why": "syringe reading"},
    "uncertainty": {"absolute": 500.0},
    "conditions": {"mode": "quasi_static", "flow_rate_m3_per_s": 1e-7},
    "source": {"seed": "000", "section": "3.1", "quote": "28 kPa"},
    "role": "calibration",
    "note": "Eq. 3",
}


def _write(tmp_path, items, name="data.json", robot="jumper"):
    path = tmp_path / name
    doc = {"format": "softjump-records", "format_version": 1, "robot": robot, "records": items}
    path.write_text(json.dumps(doc))
    return path


def test_a_good_file_loads_with_every_field(tmp_path):
    other = {
        **GOOD,
        "id": "jumper/b",
        "tolerance": {"absolute": 1e-3, "by": "seed"},
        "quantity": "apex_height_m",
        "value": 0.04,
        "role": "check",
    }
    other.pop("uncertainty")
    (a, b) = load_records(_write(tmp_path, [GOOD, other]))
    assert a.id == GOOD["id"] and a.robot == "jumper" and a.unit == "pa"
    assert a.tolerance_abs() == pytest.approx(1400.0) and a.uncertainty_abs() == 500.0
    assert a.conditions == GOOD["conditions"] and a.source["seed"] == "000"
    assert b.tolerance_abs() == 1e-3 and b.uncertainty_abs() is None and b.role == "check"
    assert a.path == str(tmp_path / "data.json")


def test_unit_suffixes_longest_first():
    assert rec.unit_suffix("speed_m_per_s") == "_m_per_s"
    assert rec.unit_suffix("time_s") == "_s"
    assert rec.unit_suffix("energy_ratio") == "_ratio"
    assert rec.unit_suffix("pressure_kpa") is None
    assert set(rec.SI_SUFFIXES) == set(rec.units._DISPLAY)


def test_the_hash_ignores_order_and_path_but_not_values(tmp_path):
    other = {**GOOD, "id": "jumper/b"}
    r1 = load_records(_write(tmp_path, [GOOD, other], "one.json"))
    r2 = load_records(_write(tmp_path, [other, GOOD], "two.json"))
    assert records_sha256(r1) == records_sha256(r2)
    r3 = load_records(_write(tmp_path, [GOOD, {**other, "value": 28001.0}], "three.json"))
    assert records_sha256(r3) != records_sha256(r1)


def _with(**changes):
    out = json.loads(json.dumps(GOOD))
    for key, value in changes.items():
        if value is _DROP:
            out.pop(key)
        else:
            out[key] = value
    return out


_DROP = object()
BAD = {
    "missing value": (_with(value=_DROP), "value"),
    "unknown suffix": (_with(quantity="snap_pressure_kpa"), "quantity"),
    "no suffix": (_with(quantity="snap"), "quantity"),
    "NaN value": (_with(value=math.nan), "value"),
    "infinite value": (_with(value=math.inf), "value"),
    "string value": (_with(value="28 kPa"), "value"),
    "negative tolerance": (_with(tolerance={"relative": -0.1, "by": "ours"}), "tolerance.relative"),
    "zero tolerance": (_with(tolerance={"absolute": 0.0, "by": "ours"}), "tolerance.absolute"),
    "tolerance without by": (_with(tolerance={"relative": 0.1}), "tolerance.by"),
    "two tolerances": (
        _with(tolerance={"relative": 0.1, "absolute": 1, "by": "ours"}),
        "tolerance",
    ),
    "negative uncertainty": (_with(uncertainty={"absolute": -1.0}), "uncertainty.absolute"),
    "unknown role": (_with(role="train"), "role"),
    "NaN condition": (_with(conditions={"pressure_pa": math.nan}), "conditions.pressure_pa"),
    "condition unit": (_with(conditions={"pressure_kpa": 31}), "conditions.pressure_kpa"),
    "condition list": (_with(conditions={"mode": [1]}), "conditions.mode"),
    "no source": (_with(source={"section": "3.3"}), "source"),
    "typo field": (_with(tolerence=1), "tolerence"),
    "missing role": (_with(role=_DROP), "role"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_every_bad_record_names_file_id_and_field(tmp_path, case):
    raw, field = BAD[case]
    path = _write(tmp_path, [raw])
    with pytest.raises(RecordError) as info:
        load_records(path)
    message = str(info.value)
    assert str(path) in message and repr(GOOD["id"]) in message and repr(field) in message
    assert "\n" not in message
    assert info.value.field == field and info.value.record_id == GOOD["id"]


def test_duplicate_ids_across_files_are_named(tmp_path):
    a = _write(tmp_path, [GOOD], "a.json")
    b = _write(tmp_path, [GOOD], "b.json")
    with pytest.raises(
        RecordError,
        match=r"b\.json: record 'jumper/quasi_static_snap': "
        r"field 'id': duplicate \(also in .*a\.json\)",
    ):
        load_records([a, b])


@pytest.mark.parametrize(
    "text, field",
    [
        ("{not json", None),
        ('{"format": "other"}', "format"),
        ('{"format": "softjump-records", "format_version": 2}', "format_version"),
        (
            '{"format": "softjump-records", "format_version": 1, "robot": "x", "records": {}}',
            "records",
        ),
        (
            '{"format": "softjump-records", "format_version": 1, "robot": "x", "records": [{}]}',
            "id",
        ),
    ],
)
def test_bad_files_name_the_file(tmp_path, text, field):
    path = tmp_path / "bad.json"
    path.write_text(text)
    with pytest.raises(RecordError) as info:
        load_records(path)
    assert str(path) in str(info.value) and info.value.field == field
    with pytest.raises(RecordError, match="does not exist"):
        load_records(tmp_path / "missing.json")


def test_robot_records_reads_the_data_folder(tmp_path, monkeypatch):
    monkeypatch.setattr(rec.paths, "robot_dir", lambda robot: tmp_path / robot)
    (tmp_path / "jumper").mkdir()
    assert rec.robot_records("jumper") == []  # no data/ folder
    (tmp_path / "jumper" / "data").mkdir()
    _write(tmp_path / "jumper" / "data", [GOOD], "seed_000.json")
    assert [r.id for r in rec.robot_records("jumper")] == [GOOD["id"]]
    _write(tmp_path / "jumper" / "data", [{**GOOD, "id": "x"}], "other.json", robot="bhsba")
    with pytest.raises(RecordError, match="field 'robot'"):
        rec.robot_records("jumper")


def test_records_round_trip_through_their_document(tmp_path):
    records = load_records(_write(tmp_path, [GOOD]))
    path = tmp_path / "again.json"
    path.write_text(json.dumps(rec.records_document("jumper", records)))
    assert records_sha256(load_records(path)) == records_sha256(records)


def test_record_error_from_a_record_or_a_message(tmp_path):
    (record,) = load_records(_write(tmp_path, [GOOD]))
    err = RecordError.at(record, "conditions.pressure_pa", "above 200 kPa")
    assert str(err) == (
        f"{record.path}: record {GOOD['id']!r}: field 'conditions.pressure_pa': above 200 kPa"
    )
    assert isinstance(err, rec.InputError) and err.field == "conditions.pressure_pa"
    assert str(RecordError("a finished message")) == "a finished message"
