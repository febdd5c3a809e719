# Sourced by the scripts here: the service URL and, when set, the bearer token.
#   AEROEL_URL     default http://127.0.0.1:8080
#   AEROELD_TOKEN  sent as "Authorization: Bearer ..." when set
AEROEL_URL=${AEROEL_URL:-http://127.0.0.1:8080}
auth=()
if [ -n "${AEROELD_TOKEN:-}" ]; then auth=(-H "Authorization: Bearer $AEROELD_TOKEN"); fi
