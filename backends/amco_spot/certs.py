"""A test certificate authority and a robot certificate for the Spot authorities (``*.spot.robot``).

The Spot SDK connects to ``<address>:<port>`` and checks the certificate against the authority of
each service (``auth.spot.robot``, ``api.spot.robot``, …), so one leaf certificate whose subject
alternative names hold ``*.spot.robot`` serves every service. The CA is what a client trusts
(``backend.spot.ca_cert``); the leaf and its key are what the emulator serves.
"""

from __future__ import annotations

import datetime
import ipaddress
import os
from dataclasses import dataclass
from pathlib import Path

from cryptography import x509
from cryptography.exceptions import InvalidSignature
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

from amco_cli.core.errors import DataError, UsageError
from amco_cli.core.files import read_bounded

CA_FILE = "ca.pem"
CERT_FILE = "robot.pem"
KEY_FILE = "robot.key"
#: the file that marks a folder as the emulator's own (its certificates may be made anew there)
PKI_MARKER = ".amco-emulator-pki"
VALID_DAYS = 30
#: A CA bundle is a few kB (the system's whole trust store is ~200 kB): more is not a certificate file.
CA_MAX_BYTES = 1024 * 1024
PEM_BEGIN = b"-----BEGIN CERTIFICATE-----"


def check_ca_cert(path: str | Path, key: str = "backend.spot.ca_cert") -> list[x509.Certificate]:
    """The certificates of a PEM CA file (``key``: the config key that named it), checked before gRPC reads it.

    gRPC takes any bytes as a CA and only fails at the TLS handshake, after its C++ log noise, as "cannot
    reach Spot": a file that is missing, not PEM (DER, a private key, a text file) or whose PEM does not
    parse is a one-line DataError naming it here instead.
    """
    path = Path(path).expanduser()
    data = read_bounded(path, CA_MAX_BYTES, "a PEM CA certificate", missing="CA certificate", note=f" ({key})")
    if PEM_BEGIN not in data:
        if b"PRIVATE KEY-----" in data:
            what = "holds a private key, not a certificate"
        elif data[:1] == b"\x30":
            what = "looks like DER: convert it with openssl x509 -inform der -outform pem"
        else:
            what = "no -----BEGIN CERTIFICATE----- line"
        raise DataError(f"{path}: not a PEM CA certificate ({key}): {what}")
    try:
        return x509.load_pem_x509_certificates(data)
    except ValueError:  # cryptography's own text is a Rust parser's debug dump
        raise DataError(f"{path}: not a valid PEM CA certificate ({key}): a BEGIN CERTIFICATE block does not "
                        "decode as an X.509 certificate") from None


@dataclass(frozen=True)
class TestPki:
    """Paths of a CA certificate, and the robot certificate and key it signed."""

    ca_cert: Path
    cert: Path
    key: Path

    def server_credentials(self) -> tuple[bytes, bytes]:
        """(private key PEM, certificate chain PEM) as gRPC's ssl_server_credentials wants them."""
        return self.key.read_bytes(), self.cert.read_bytes() + self.ca_cert.read_bytes()


def _name(common_name: str) -> x509.Name:
    org = x509.NameAttribute(NameOID.ORGANIZATION_NAME, "AMCO Spot emulator")
    return x509.Name([org, x509.NameAttribute(NameOID.COMMON_NAME, common_name)])


def _write(path: Path, data: bytes, private: bool = False) -> None:
    path.write_bytes(data)
    if private:
        os.chmod(path, 0o600)


def make_test_pki(directory: str | Path, common_name: str = "AMCO test robot CA") -> TestPki:
    """Generate a fresh CA and a robot certificate (SAN ``*.spot.robot``, ``localhost``, 127.0.0.1) in ``directory``."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    now = datetime.datetime.now(datetime.UTC)
    start, end = now - datetime.timedelta(minutes=5), now + datetime.timedelta(days=VALID_DAYS)

    ca_key = ec.generate_private_key(ec.SECP256R1())
    ca_name = _name(common_name)
    ca_cert = (
        x509.CertificateBuilder()
        .subject_name(ca_name)
        .issuer_name(ca_name)
        .public_key(ca_key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(start)
        .not_valid_after(end)
        .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
        .add_extension(
            x509.KeyUsage(
                digital_signature=True,
                content_commitment=False,
                key_encipherment=False,
                data_encipherment=False,
                key_agreement=False,
                key_cert_sign=True,
                crl_sign=True,
                encipher_only=False,
                decipher_only=False,
            ),
            critical=True,
        )
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(ca_key.public_key()), critical=False)
        .sign(ca_key, hashes.SHA256())
    )

    key = ec.generate_private_key(ec.SECP256R1())
    san = x509.SubjectAlternativeName(
        [
            x509.DNSName("*.spot.robot"),
            x509.DNSName("localhost"),
            x509.IPAddress(ipaddress.ip_address("127.0.0.1")),
        ]
    )
    cert = (
        x509.CertificateBuilder()
        .subject_name(_name("spot.robot"))
        .issuer_name(ca_name)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(start)
        .not_valid_after(end)
        .add_extension(san, critical=False)
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .add_extension(x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH]), critical=False)
        .add_extension(x509.AuthorityKeyIdentifier.from_issuer_public_key(ca_key.public_key()), critical=False)
        .sign(ca_key, hashes.SHA256())
    )

    pki = TestPki(d / CA_FILE, d / CERT_FILE, d / KEY_FILE)
    _write(pki.ca_cert, ca_cert.public_bytes(serialization.Encoding.PEM))
    _write(pki.cert, cert.public_bytes(serialization.Encoding.PEM))
    _write(
        pki.key,
        key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption()),
        private=True,
    )
    return pki


def load_or_make_test_pki(directory: str | Path) -> TestPki:
    """The CA and robot certificate in ``directory`` if all three files are there and still valid, else new ones.

    Keeping a ``--cert-dir`` lets a lab trust the emulator's CA once and reuse it across runs. New ones are written
    only into a new or empty folder or one the emulator made (``PKI_MARKER``): a folder that holds other files — a
    user's own CA or keys — is refused, never overwritten (issue 45).
    """
    d = Path(directory)
    if d.exists() and not d.is_dir():
        raise UsageError(f"--cert-dir {d}: not a directory")
    pki = TestPki(d / CA_FILE, d / CERT_FILE, d / KEY_FILE)
    if all(p.is_file() for p in (pki.ca_cert, pki.cert, pki.key)):
        try:
            cert = x509.load_pem_x509_certificate(pki.cert.read_bytes())
            ca = x509.load_pem_x509_certificate(pki.ca_cert.read_bytes())
            cert.verify_directly_issued_by(ca)
            if cert.not_valid_after_utc > datetime.datetime.now(datetime.UTC) + datetime.timedelta(days=1):
                return pki
        except (ValueError, TypeError, InvalidSignature):
            pass
    held = sorted(p.name for p in d.iterdir()) if d.is_dir() else []
    if held and not (d / PKI_MARKER).is_file():
        shown = ", ".join(held[:3]) + (f" and {len(held) - 3} more" if len(held) > 3 else "")
        raise UsageError(f"--cert-dir {d}: holds files the emulator did not make ({shown}); give a new or empty "
                         "folder (nothing in it was changed)")
    made = make_test_pki(d)
    (d / PKI_MARKER).write_text("certificates made by `amco spot-emulator`; it may replace them\n")
    return made
