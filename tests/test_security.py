"""Security: API keys (stored hashed) on every route but the probes and the dashboard's page, per-key rate limits,
TLS on gRPC between the orchestrator and the stages (certificates made here, at test time), no internal address in
an HTTP error body, and no key in any log line."""
import io
import ipaddress
import json
import logging
import os
import subprocess
import sys
from datetime import datetime, timedelta, timezone
from pathlib import Path

import httpx
import jsonschema
import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError

from orchestrator.app import create_app
from orchestrator.auth import ApiKeys, TokenBucket, hash_key, new_key, parse_entries
from orchestrator.cli import main as cli_main
from orchestrator.settings import OrchestratorSettings
from orchestrator.stages import GrpcStages
from ovalgrasp.health_probe import serving
from ovalgrasp.launcher import _free_port, start_cluster, start_stage
from ovalgrasp.tls import TlsSettings
from ovalgrasp.sample import sample_form

KEY, OTHER = new_key(), new_key()
KEYS = f"{hash_key(KEY)} robot-1, {hash_key(OTHER)} eval"


def _form():
    data, files = sample_form()
    return data, files


def _bearer(key):
    return {"Authorization": f"Bearer {key}"}


def _dead_stages(monkeypatch) -> list[int]:
    """gRPC stages at loopback ports where nothing listens (every call UNAVAILABLE), made in the app's loop."""
    ports = [_free_port("127.0.0.1") for _ in range(4)]
    for stage, port in zip(("DECOMPOSER", "SEGMENTER", "PROPOSER", "SCORER"), ports):
        monkeypatch.setenv(f"OVALGRASP_{stage}_ADDR", f"127.0.0.1:{port}")
    return ports


# --- keys and buckets -------------------------------------------------------------------------------------------

def test_key_entries_parse_and_a_bad_one_is_named_by_its_place_not_its_text():
    digest = hash_key(KEY)[7:]
    assert parse_entries(f"# robots\n{hash_key(KEY)} robot-1\n\n{hash_key(OTHER)}", "f") == {
        digest: "robot-1", hash_key(OTHER)[7:]: f"sha256:{hash_key(OTHER)[7:19]}"}
    with pytest.raises(ValueError, match="OVALGRASP_API_KEYS: entry 2") as exc:
        parse_entries(f"{hash_key(KEY)}, {KEY}", "OVALGRASP_API_KEYS")  # a key pasted instead of its hash
    assert KEY not in str(exc.value)
    with pytest.raises(ValidationError) as exc:
        OrchestratorSettings(api_keys=KEY)
    assert "OVALGRASP_API_KEYS: entry 1" in str(exc.value) and KEY[:12] not in str(exc.value)
    with pytest.raises(ValidationError, match="OVALGRASP_API_KEYS_FILE: cannot read"):
        OrchestratorSettings(api_keys_file="/nonexistent/keys")
    assert ApiKeys.from_settings(OrchestratorSettings()) is None  # none configured: the API is open


def test_a_token_bucket_allows_its_burst_then_its_rate():
    now = [0.0]
    bucket = TokenBucket(rate_per_s=2.0, burst=3, clock=lambda: now[0])
    assert [bucket.take() for _ in range(3)] == [0.0, 0.0, 0.0]
    assert bucket.take() == pytest.approx(0.5)  # empty: the next token in 1/rate
    now[0] += 0.5
    assert bucket.take() == 0.0 and bucket.take() == pytest.approx(0.5)
    now[0] += 100
    assert [bucket.take() for _ in range(4)][:3] == [0.0] * 3  # refilled to its burst, not beyond


def test_the_cli_makes_a_key_and_hashes_one(capsys, monkeypatch, tmp_path):
    assert cli_main(["api-key", "--name", "robot-1"]) == 0
    made = json.loads(capsys.readouterr().out)
    assert made["entry"] == f"{hash_key(made['key'])} robot-1" and len(made["key"]) > 40
    monkeypatch.setattr(sys, "stdin", io.StringIO(made["key"] + "\n"))
    assert cli_main(["api-key", "--hash"]) == 0
    assert capsys.readouterr().out.strip() == hash_key(made["key"])
    keys_file = tmp_path / "keys"
    keys_file.write_text(made["entry"] + "\n")
    assert OrchestratorSettings(api_keys_file=keys_file).api_key_names() == {hash_key(made["key"])[7:]: "robot-1"}
    with pytest.raises(SystemExit):
        cli_main(["api-key", "--name", "has space"])


# --- the HTTP API with keys ---------------------------------------------------------------------------------------

@pytest.fixture()
def guarded(monkeypatch):
    ports = _dead_stages(monkeypatch)
    settings = OrchestratorSettings(api_keys=KEYS, api_key_rate_per_s=0.5, api_key_burst=3)
    with TestClient(create_app(None, settings)) as client:
        yield client, ports


def test_keys_guard_every_route_but_the_probes_and_the_dashboard_page(guarded, caplog):
    client, ports = guarded
    caplog.set_level(logging.DEBUG)
    assert client.get("/healthz").status_code == 200
    assert client.get("/readyz").status_code == 503  # answered without a key (the stages are down here)
    assert client.get("/metrics").status_code == 200
    # The page and its files hold no data (a browser cannot send a key with a page load); what they fetch needs one.
    for path in ("/dashboard", "/dashboard/static/dashboard.js", "/dashboard/static/dashboard.css"):
        assert client.get(path).status_code == 200, path
    for path in ("/openapi.json", "/docs", "/v1/requests/abc/overlay.png", "/v1/jobs/abc", "/v1/dashboard/summary",
                 "/dashboard/", "/dashboard/static/", "/dashboard/static/missing.js",
                 "/dashboard/static/%2e%2e/auth.py"):
        r = client.get(path)
        assert r.status_code == 401 and "Authorization: Bearer" in r.json()["detail"], path
        assert r.headers["WWW-Authenticate"].startswith("Bearer")
    wrong = client.get("/v1/jobs/abc", headers=_bearer("ovg_" + "x" * 43))
    assert wrong.status_code == 401 and wrong.json() == {"detail": "invalid API key"}
    assert client.get("/v1/jobs/abc", headers={"Authorization": f"Basic {KEY}"}).status_code == 401
    # Nothing is read for a request without a key: a 40 MB body is a 401, not a 413.
    big = client.post("/v1/grasp", content=b"0" * (40 << 20), headers={"content-type": "application/json"})
    assert big.status_code == 401
    assert client.get("/v1/requests/abc/overlay.png", headers=_bearer(KEY)).status_code == 404

    data, files = _form()
    down = client.post("/v1/grasp", data=data, files=files, headers=_bearer(KEY))
    stage = down.json()["stage"]
    assert down.status_code == 503 and stage in ("decompose", "propose")  # the two run side by side: either first
    assert "127.0.0.1" not in down.text and not any(str(p) in down.text for p in ports), down.text
    assert f"stage {stage} unavailable" in caplog.text and "127.0.0.1" in caplog.text  # the detail: logged
    assert "unknown API key" in caplog.text  # refusals are logged ...
    assert KEY not in caplog.text and OTHER not in caplog.text  # ... and no key ever is


def test_each_key_has_its_own_rate_limit(guarded):
    client, _ = guarded
    path = "/v1/requests/abc/heatmap.png"
    assert [client.get(path, headers=_bearer(KEY)).status_code for _ in range(3)] == [404] * 3  # its burst
    limited = client.get(path, headers=_bearer(KEY))
    assert limited.status_code == 429 and "robot-1" in limited.json()["detail"]
    assert int(limited.headers["Retry-After"]) == limited.json()["retry_after_s"] == 2  # one token per 2 s
    assert client.get(path, headers=_bearer(OTHER)).status_code == 404  # another key: its own bucket
    assert client.get("/healthz").status_code == 200  # probes are never limited


def test_with_keys_the_document_declares_the_scheme_401_and_429(guarded):
    client, _ = guarded
    doc = client.get("/openapi.json", headers=_bearer(KEY)).json()
    scheme = doc["components"]["securitySchemes"]["ApiKey"]
    assert (scheme["type"], scheme["scheme"]) == ("http", "bearer")
    for path, operations in doc["paths"].items():
        for op in operations.values():
            if path in ("/healthz", "/readyz", "/metrics", "/dashboard"):
                assert "security" not in op and "401" not in op["responses"], path
            else:
                assert op["security"] == [{"ApiKey": []}] and {"401", "429"} <= set(op["responses"]), path
    grasp = doc["paths"]["/v1/grasp"]["post"]["responses"]
    assert "rate limit" in grasp["429"]["description"] and "at capacity" in grasp["429"]["description"]

    def validate(name, body):
        jsonschema.Draft202012Validator({**doc["components"]["schemas"][name], "components": doc["components"]}
                                        ).validate(body)
    validate("Unauthorized", client.get("/v1/jobs/abc").json())
    for _ in range(3):
        client.get("/v1/jobs/abc", headers=_bearer(OTHER))
    validate("Busy", client.get("/v1/jobs/abc", headers=_bearer(OTHER)).json())


def test_without_keys_the_api_stays_open_and_undocumented_by_them(monkeypatch):
    _dead_stages(monkeypatch)
    with TestClient(create_app(None, OrchestratorSettings())) as client:
        doc = client.get("/openapi.json").json()
        assert "securitySchemes" not in doc.get("components", {})
        assert "401" not in doc["paths"]["/v1/grasp"]["post"]["responses"]
        assert client.get("/v1/requests/abc/overlay.png").status_code == 404


# --- TLS on gRPC ----------------------------------------------------------------------------------------------------

def _pki_cryptography(folder: Path) -> None:
    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

    def write(name, key, cert):
        (folder / f"{name}.key").write_bytes(key.private_bytes(serialization.Encoding.PEM,
                                                               serialization.PrivateFormat.PKCS8,
                                                               serialization.NoEncryption()))
        (folder / f"{name}.pem").write_bytes(cert.public_bytes(serialization.Encoding.PEM))

    def issue(cn, issuer=None, sans=(), usages=()):
        key = ec.generate_private_key(ec.SECP256R1())
        subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)])
        now = datetime.now(timezone.utc)
        builder = (x509.CertificateBuilder().subject_name(subject)
                   .issuer_name(issuer[1].subject if issuer else subject).public_key(key.public_key())
                   .serial_number(x509.random_serial_number()).not_valid_before(now - timedelta(minutes=5))
                   .not_valid_after(now + timedelta(days=1))
                   .add_extension(x509.BasicConstraints(ca=issuer is None, path_length=None), critical=True))
        if sans:
            builder = builder.add_extension(x509.SubjectAlternativeName(list(sans)), critical=False)
        if usages:
            builder = builder.add_extension(x509.ExtendedKeyUsage(list(usages)), critical=False)
        return key, builder.sign(issuer[0] if issuer else key, hashes.SHA256())

    ca = issue("ca")
    write("ca", *ca)
    write("other-ca", *issue("other-ca"))
    sans = (x509.DNSName("localhost"), x509.IPAddress(ipaddress.ip_address("127.0.0.1")))
    write("server", *issue("localhost", ca, sans, (ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH)))
    write("client", *issue("orchestrator", ca, (), (ExtendedKeyUsageOID.CLIENT_AUTH,)))


def _pki_openssl(folder: Path) -> None:
    def run(*args):
        subprocess.run(["openssl", *args], cwd=folder, check=True, capture_output=True)
    ec_key = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]
    for ca in ("ca", "other-ca"):
        run("req", "-x509", *ec_key, "-keyout", f"{ca}.key", "-out", f"{ca}.pem", "-days", "1", "-subj", f"/CN={ca}",
            "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign,cRLSign")
    leaves = {"server": ("localhost", "subjectAltName=DNS:localhost,IP:127.0.0.1\n"
                                      "extendedKeyUsage=serverAuth,clientAuth\n"),
              "client": ("orchestrator", "extendedKeyUsage=clientAuth\n")}
    for name, (cn, ext) in leaves.items():
        (folder / f"{name}.ext").write_text(ext)
        run("req", *ec_key, "-keyout", f"{name}.key", "-out", f"{name}.csr", "-subj", f"/CN={cn}")
        run("x509", "-req", "-in", f"{name}.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial",
            "-out", f"{name}.pem", "-days", "1", "-extfile", f"{name}.ext")


@pytest.fixture(scope="module")
def pki(tmp_path_factory) -> Path:
    """A CA, a server certificate (localhost, 127.0.0.1), a client certificate, and a CA nobody trusts."""
    folder = tmp_path_factory.mktemp("pki")
    try:
        import cryptography  # noqa: F401
        _pki_cryptography(folder)
    except ImportError:
        _pki_openssl(folder)
    return folder


def _tls_env(pki: Path, **extra) -> dict:
    return {"OVALGRASP_GRPC_TLS_CERT": str(pki / "server.pem"), "OVALGRASP_GRPC_TLS_KEY": str(pki / "server.key"),
            **extra}


def _healthy(address: str, tls: TlsSettings | None) -> bool:
    """The orchestrator's own channel (GrpcStages) to `address`, asked for every stage's health."""
    import asyncio

    async def check():
        stages = GrpcStages(address, address, address, address, tls=tls)
        try:
            return all((await stages.health()).values())
        finally:
            await stages.close()
    return asyncio.run(check())


def test_tls_between_the_orchestrator_and_a_stage(pki):
    proc, address = start_stage("scorer.server", env={**os.environ, **_tls_env(pki)})
    try:
        assert _healthy(address, TlsSettings(ca=pki / "ca.pem"))
        assert not _healthy(address, None)  # plaintext to a TLS port: no answer
        assert not _healthy(address, TlsSettings(ca=pki / "other-ca.pem"))  # a certificate nobody we trust signed
        replicas = f"{address},{address}"  # a list of replicas: verified against the first one's name
        assert _healthy(replicas, TlsSettings(ca=pki / "ca.pem"))
        assert serving(address, tls=TlsSettings(ca=pki / "ca.pem")) and not serving(address)  # the health probe
    finally:
        proc.kill()
        proc.wait()


def test_mutual_tls_refuses_a_client_without_a_certificate(pki):
    env = {**os.environ, **_tls_env(pki, OVALGRASP_GRPC_TLS_CA=str(pki / "ca.pem"),
                                    OVALGRASP_GRPC_TLS_REQUIRE_CLIENT_CERT="true")}
    proc, address = start_stage("scorer.server", env=env)
    try:
        assert not _healthy(address, TlsSettings(ca=pki / "ca.pem"))
        assert _healthy(address, TlsSettings(ca=pki / "ca.pem", cert=pki / "client.pem", key=pki / "client.key"))
    finally:
        proc.kill()
        proc.wait()


def test_a_bad_tls_configuration_fails_at_start(pki):
    with pytest.raises(ValidationError, match="together"):
        TlsSettings(cert=pki / "server.pem")
    with pytest.raises(ValidationError, match="not a readable file"):
        TlsSettings(ca=pki / "missing.pem")
    with pytest.raises(ValidationError, match="needs OVALGRASP_GRPC_TLS_CA"):
        TlsSettings(cert=pki / "server.pem", key=pki / "server.key", require_client_cert=True)


# --- all of it, as `ovalgrasp up` runs it ---------------------------------------------------------------------------

@pytest.mark.slow
def test_a_cluster_with_keys_and_tls_serves_only_keyed_requests_and_hides_its_addresses(pki, tmp_path):
    log_path = tmp_path / "services.log"
    env = {"OVALGRASP_API_KEYS": KEYS, **_tls_env(pki, OVALGRASP_GRPC_TLS_CA=str(pki / "ca.pem"))}
    with open(log_path, "w") as log_file:
        cluster = start_cluster(env=env, log_to=log_file.fileno(), startup_timeout=240)
        try:
            assert httpx.get(f"{cluster.url}/readyz", timeout=5).status_code == 200  # TLS stages, no key needed
            data, files = _form()

            def post(**kw):
                return httpx.post(f"{cluster.url}/v1/grasp", data=data, files=files, timeout=120, **kw)
            assert post().status_code == 401
            ok = post(headers=_bearer(KEY))
            assert ok.status_code == 200 and ok.json()["selected_grasp"] is not None, ok.text
            overlay = f"{cluster.url}/v1/requests/{ok.json()['request_id']}/overlay.png"
            assert httpx.get(overlay).status_code == 401 and httpx.get(overlay, headers=_bearer(KEY)).status_code == 200

            scorer_port = cluster.addresses["scorer"].rsplit(":", 1)[1]
            cluster.kill_stage("scorer")
            down = post(headers=_bearer(KEY))
            assert down.status_code == 503 and down.json()["stage"] == "score", down.text
            assert "127.0.0.1" not in down.text and scorer_port not in down.text, down.text
        finally:
            cluster.stop()
    lines = [json.loads(line) for line in log_path.read_text().splitlines() if line.startswith("{")]
    assert any("TLS" in e["message"] for e in lines if "listening" in e["message"])
    warned = [e["message"] for e in lines if e["service"] == "orchestrator" and e["severity"] == "WARNING"]
    assert any("stage score unavailable" in m and "127.0.0.1" in m for m in warned), warned  # logged, not sent
    assert KEY not in log_path.read_text()
