#!/usr/bin/env bash
# The uavroute CLI against a uavrouted that wants a token and speaks TLS
# (a certificate made for the test): --token-file, UAVROUTE_TOKEN, --tls,
# --tls-ca and UAVROUTE_TLS_CA, and the errors without them.
set -euo pipefail
uavrouted=$1 uavroute=$2 make_cert=$3
. "$(dirname "$0")/cli_lib.sh"

"$make_cert" "$work/cert.pem" "$work/key.pem"
token=cli-test-token-0123456789abcdef
(umask 077 && echo "$token" > "$work/token")
start_server --token-file "$work/token" --tls-cert "$work/cert.pem" --tls-key "$work/key.pem"

run --token-file "$work/token" --tls-ca "$work/cert.pem" mission list
want_rc 0 "--token-file and --tls-ca"; has "no missions" "$work/out"
UAVROUTE_TOKEN=$token UAVROUTE_TLS_CA=$work/cert.pem run --tls mission list
want_rc 0 "UAVROUTE_TOKEN and UAVROUTE_TLS_CA"
run mission list --tls-ca "$work/cert.pem"
want_rc 1 "no token"; has "unauthorized" "$work/err"; has "token-file" "$work/err"
run --token-file "$work/token" --tls mission list
want_rc 1 "an unknown certificate"; has "TLS handshake" "$work/err"
UAVROUTE_TOKEN=wrong-token-0123456789 run --tls-ca "$work/cert.pem" mission list
want_rc 1 "a wrong token"; has "wrong token" "$work/err"
run --token-file "$work/missing" --tls-ca "$work/cert.pem" mission list
want_rc 2 "a missing token file"; has "missing" "$work/err"
echo "auth cli: 6 passed, 0 failed"
