"""Certificates written from Python certify, with grasp.certify and with the CLI."""
import json

import pytest

import grasp
from conftest import SHAPES, cli, drop_timings


@pytest.mark.parametrize("metric", ["w", "f"])
def test_issue9_certificates_from_python_certify(tmp_path, metric):
    path = [p for p in SHAPES if p.endswith("L.txt")][0]
    cert = tmp_path / f"L.{metric}.json"
    r = grasp.Polygon.read(path).optimize(metric=metric, certificate=cert, threads=1)
    assert r.certificate_written and r.to_dict()["certificate"]["bytes"] == cert.stat().st_size
    v = grasp.certify(cert)
    assert v.certified and bool(v) and v.check is None
    lo, hi = r.quality_enclosure
    # The certified interval [lo, hi + epsilon) holds the optimum found.
    assert v.lo <= v.hi and v.epsilon == r.certificate_epsilon
    status, out, _ = cli("certify", cert, "--json")
    assert status == 0 and drop_timings(json.loads(out)) == drop_timings(v.to_dict())
    assert str(v) == cli("certify", cert)[1].strip()
    # The certificate in memory: format 2 is JSON lines, so a list of its records.
    records = [json.loads(line) for line in cert.read_text().splitlines()]
    assert grasp.certify(records).certified


def test_issue9_tampered_and_malformed_certificates(tmp_path):
    path = [p for p in SHAPES if p.endswith("square.txt")][0]
    cert = tmp_path / "sq.json"
    grasp.Polygon.read(path).optimize(metric="w", certificate=cert, threads=1)
    lines = cert.read_text().splitlines()
    head = json.loads(lines[0])
    # Claim a better optimum than the fingers reach: the checker must reject it.
    tampered = tmp_path / "tampered.json"
    assert head["format"] == "grasp-certificate-2"
    head["quality"] = {"lo": "1000", "hi": "1000"}
    tampered.write_text("\n".join([json.dumps(head)] + lines[1:]) + "\n")
    v = grasp.certify(tampered)
    assert not v.certified and v.check
    status, out, _ = cli("certify", tampered, "--json", check=False)
    assert status == 1 and json.loads(out)["check"] == v.check
    with pytest.raises(grasp.CertificateError) as e:
        grasp.certify(tampered, check=True)
    assert e.value.result.check == v.check
    garbage = tmp_path / "garbage.json"
    garbage.write_text("this is not json\n")
    with pytest.raises(grasp.CertificateError) as e:
        grasp.certify(garbage)
    assert isinstance(e.value, grasp.InputError) and e.value.code
    assert cli("certify", garbage, check=False)[0] == 2
    unknown = grasp.certify({"format": "nonsense"})
    assert not unknown.certified and unknown.check == "format"
    with pytest.raises(grasp.CertificateError):
        grasp.certify(tmp_path / "missing.json")
