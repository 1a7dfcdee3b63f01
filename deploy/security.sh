#!/usr/bin/env bash
# deploy/security.sh DIR [AGENT...]: creates everything DDS Security needs to run vbrl with
# Debian's Cyclone DDS plugins (authentication, access control, cryptography; docs/DESIGN.md
# "DDS Security"):
#   DIR/ca.pem, ca.key        the CA: signs every identity, the governance and the permissions
#   DIR/governance.p7s        signed governance: no unauthenticated participant joins; discovery,
#                             liveliness and every topic's submessages (samples, heartbeats,
#                             acknowledgements) encrypted with AES-GCM, so signed too
#   DIR/ROLE/cert.pem, key.pem   one identity per role, signed by the CA
#   DIR/ROLE/permissions.p7s     what that role may publish and subscribe, signed by the CA
#   DIR/AGENT/...                an agent identity of its own per AGENT name (below)
# Roles (docs/PROTOCOL.md "Security"; a grant holds in every partition unless one is named):
#   server    publishes vbrl/action, vbrl/action_batch, vbrl/mission, vbrl/status, rt/vbrl/status (the
#             status as ROS 2's /vbrl/status), vbrl/control_reply;
#             subscribes vbrl/state, vbrl/state_batch, vbrl/mission_request, vbrl/control_request,
#             vbrl/control_change
#   agent     publishes vbrl/state, vbrl/state_batch, vbrl/mission_request, vbrl/sim_pose,
#             vbrl/sim_frame; subscribes vbrl/action, vbrl/action_batch and vbrl/mission in
#             partitions vbrl-reply-agent-* only,
#             vbrl/status, vbrl/view_request, vbrl/referee
#   control   publishes vbrl/control_request, vbrl/control_change (save, load: this role only);
#             subscribes vbrl/control_reply in partitions vbrl-qctl-* only, vbrl/status
#   observer  subscribes vbrl/status, rt/vbrl/status
#   dashboard publishes vbrl/control_request (reads only), vbrl/view_request; subscribes
#             vbrl/status, vbrl/state, vbrl/action, vbrl/state_batch, vbrl/action_batch,
#             vbrl/control_reply in partitions
#             vbrl-dashboard-* only, vbrl/sim_pose, vbrl/sim_frame
#   referee   publishes vbrl/referee
# An AGENT name (1 to 20 of A-Z a-z 0-9 _, not a role's) is an identity with the agent role's
# grants, subject "CN=vbrl agent AGENT", reading vbrl/action, vbrl/action_batch and vbrl/mission only in partitions
# vbrl-reply-AGENT-*: the partition an agent process with that identity answers in
# (common/topics.h), so one robot's certificate reads no other robot's actions or missions.
# deploy/security.sh --add-agent DIR AGENT... adds agent identities to an existing DIR, signed
# by its CA (DIR/ca.key), with the validity and domains of the environment it runs in.
# Every vbrl binary then runs secured with VBRL_SECURITY=DIR:ROLE (or DIR:AGENT) in its
# environment. The XML sources (governance.xml, ROLE/permissions.xml) are kept beside their
# signed copies for reading. DIR must not exist yet or be empty, so an existing CA is never
# overwritten (nor, with --add-agent, an existing identity).
# Options (environment): VBRL_SECURITY_DAYS (validity of certificates and permissions, default
# 3650), VBRL_SECURITY_DOMAINS ("MIN MAX", the DDS domain ids covered, default "0 230"),
# VBRL_SECURITY_METADATA (protection of every topic's submessages: ENCRYPT, the default, or SIGN)
# and VBRL_SECURITY_DATA (a second, separate protection of each sample's payload: NONE, the
# default, or ENCRYPT). The default encrypts each submessage once, the sample's payload inside
# it; DATA=ENCRYPT adds the payload's own encryption (end to end, should a relay ever forward
# the samples), one more AES-GCM operation per sample at each end. SIGN needs DATA=ENCRYPT, so
# that no payload goes out in clear (SIGN + ENCRYPT was the default before; docs/DESIGN.md).
set -euo pipefail

usage() {
  echo "usage: deploy/security.sh DIR [AGENT...]   (DIR must not exist or be empty)" >&2
  echo "       deploy/security.sh --add-agent DIR AGENT...   (DIR made by deploy/security.sh, with its ca.key)" >&2
  exit 2
}
roles=(server agent control observer dashboard referee)
add_agents=false
if [[ ${1:-} == --add-agent ]]; then
  add_agents=true
  shift
  (($# >= 2)) || usage
fi
(($# >= 1)) || usage
dir=$1
shift
agents=("$@")
for agent in "${agents[@]}"; do
  [[ $agent =~ ^[A-Za-z0-9_]{1,20}$ ]] ||
    { echo "security: agent name '$agent' must be 1 to 20 of A-Z a-z 0-9 _ (it names the partitions vbrl-reply-$agent-*)" >&2; exit 2; }
  for role in "${roles[@]}"; do
    [[ $agent != "$role" ]] || { echo "security: agent name '$agent' is a role's; choose another" >&2; exit 2; }
  done
done
if $add_agents; then
  for f in ca.pem ca.key governance.p7s; do
    [[ -r $dir/$f ]] || { echo "security: $dir/$f not found; --add-agent needs a DIR made by deploy/security.sh" >&2; exit 1; }
  done
  for agent in "${agents[@]}"; do
    [[ ! -e $dir/$agent ]] || { echo "security: $dir/$agent exists; refusing to overwrite an identity" >&2; exit 1; }
  done
elif [[ -e $dir && -n $(ls -A "$dir" 2>/dev/null) ]]; then
  echo "security: $dir is not empty; refusing to overwrite an existing CA" >&2
  exit 1
fi
command -v openssl >/dev/null || { echo "security: openssl not found (deploy/setup.sh installs it)" >&2; exit 1; }
days=${VBRL_SECURITY_DAYS:-3650}
metadata_protection=${VBRL_SECURITY_METADATA:-ENCRYPT}
data_protection=${VBRL_SECURITY_DATA:-NONE}
[[ $metadata_protection == SIGN || $metadata_protection == ENCRYPT ]] ||
  { echo "security: VBRL_SECURITY_METADATA must be SIGN or ENCRYPT, not '$metadata_protection'" >&2; exit 2; }
[[ $data_protection == NONE || $data_protection == ENCRYPT ]] ||
  { echo "security: VBRL_SECURITY_DATA must be NONE or ENCRYPT, not '$data_protection'" >&2; exit 2; }
[[ $metadata_protection == ENCRYPT || $data_protection == ENCRYPT ]] ||
  { echo "security: VBRL_SECURITY_METADATA=SIGN with VBRL_SECURITY_DATA=NONE would send every sample in clear; set one to ENCRYPT" >&2; exit 2; }
read -r domain_min domain_max <<<"${VBRL_SECURITY_DOMAINS:-0 230}"
mkdir -p "$dir"
umask 077  # private keys readable by their owner only

# sign_xml IN OUT: S/MIME signature by the CA, as the DDS Security specification requires for
# governance and permissions documents.
sign_xml() { openssl smime -sign -in "$1" -text -out "$2" -signer "$dir/ca.pem" -inkey "$dir/ca.key"; }

domains_xml="<domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>"

make_ca_and_governance() {
  # ---- the CA ---------------------------------------------------------------------------------
  # ECDSA P-256: one of the two key types Cyclone's authentication plugin accepts (RSA-2048 is
  # the other), and the cheaper handshake.
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca.key"
  openssl req -x509 -new -key "$dir/ca.key" -sha256 -days "$days" -subj "/O=vbrl/CN=vbrl CA" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -out "$dir/ca.pem" 2>/dev/null

  # ---- governance -------------------------------------------------------------------------------
  # No unauthenticated participant; join access control, so a participant must also hold valid
  # permissions; discovery and liveliness encrypted; on every topic read and write access
  # control and every submessage encrypted with AES-GCM, which authenticates as it encrypts: a
  # sample's header and payload, heartbeats and acknowledgements are neither read, forged nor
  # altered on the wire. The keys are the writer's, given only to the readers its permissions
  # match. RTPS-message protection stays NONE: its key is the participant's, which every
  # authenticated participant gets, so an observer could read the actions it overhears.
  cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains_xml
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$metadata_protection</metadata_protection_kind>
          <data_protection_kind>$data_protection</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign_xml "$dir/governance.xml" "$dir/governance.p7s"
}

# ---- identities and permissions per role ---------------------------------------------------------
# A grant is TOPIC (in every partition) or TOPIC@PARTITION (in the partitions that pattern names).
publishes() {
  case $1 in
    server) echo "vbrl/action vbrl/action_batch vbrl/mission vbrl/status rt/vbrl/status vbrl/control_reply" ;;
    agent) echo "vbrl/state vbrl/state_batch vbrl/mission_request vbrl/sim_pose vbrl/sim_frame" ;;
    control) echo "vbrl/control_request vbrl/control_change" ;;
    observer) echo "" ;;
    dashboard) echo "vbrl/control_request vbrl/view_request" ;;
    referee) echo "vbrl/referee" ;;
  esac
}
# subscribes ROLE NAME: an agent identity NAME reads actions and missions only in its own reply partitions.
subscribes() {
  case $1 in
    server) echo "vbrl/state vbrl/state_batch vbrl/mission_request vbrl/control_request vbrl/control_change" ;;
    agent) echo "vbrl/action@vbrl-reply-$2-* vbrl/action_batch@vbrl-reply-$2-* vbrl/mission@vbrl-reply-$2-* vbrl/status vbrl/view_request vbrl/referee" ;;
    control) echo "vbrl/control_reply@vbrl-qctl-* vbrl/status" ;;
    observer) echo "vbrl/status rt/vbrl/status" ;;
    dashboard) echo "vbrl/status vbrl/state vbrl/action vbrl/state_batch vbrl/action_batch vbrl/control_reply@vbrl-dashboard-* vbrl/sim_pose vbrl/sim_frame" ;;
    referee) echo "" ;;
  esac
}
# criteria KIND GRANTS...: one <publish> or <subscribe> block per partition pattern named
# (* for a bare TOPIC), or nothing for no grants.
criteria() {
  local kind=$1 grant partition
  shift
  local -A topics_in=()
  for grant in "$@"; do
    if [[ $grant == *@* ]]; then partition=${grant#*@}; else partition='*'; fi
    topics_in[$partition]+="            <topic>${grant%%@*}</topic>"$'\n'
  done
  for partition in "${!topics_in[@]}"; do
    echo "        <$kind>"
    echo "          <topics>"
    printf '%s' "${topics_in[$partition]}"
    echo "          </topics>"
    echo "          <partitions><partition>$partition</partition></partitions>"
    echo "        </$kind>"
  done
}
not_before=$(date -u +%Y-%m-%dT%H:%M:%S -d '-1 day')
not_after=$(date -u +%Y-%m-%dT%H:%M:%S -d "+$days days")
# identity NAME ROLE COMMON_NAME: DIR/NAME/{cert.pem,key.pem,permissions.p7s} for subject
# "CN=COMMON_NAME,O=vbrl" with ROLE's grants.
identity() {
  local name=$1 role=$2 common_name=$3
  mkdir -p "$dir/$name"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/$name/key.pem"
  openssl req -new -key "$dir/$name/key.pem" -subj "/O=vbrl/CN=$common_name" -out "$dir/$name/cert.csr"
  openssl x509 -req -in "$dir/$name/cert.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca.key" -CAcreateserial \
    -days "$days" -sha256 -out "$dir/$name/cert.pem" 2>/dev/null
  rm "$dir/$name/cert.csr"
  cat >"$dir/$name/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="vbrl_$name">
      <subject_name>CN=$common_name,O=vbrl</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        $domains_xml
$(criteria publish $(publishes "$role"))
$(criteria subscribe $(subscribes "$role" "$name"))
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign_xml "$dir/$name/permissions.xml" "$dir/$name/permissions.p7s"
  chmod 644 "$dir/$name/cert.pem" "$dir/$name"/permissions.*
}

if ! $add_agents; then
  make_ca_and_governance
  for role in "${roles[@]}"; do identity "$role" "$role" "vbrl $role"; done
  chmod 644 "$dir/ca.pem" "$dir"/*.xml "$dir"/*.p7s
fi
for agent in "${agents[@]}"; do identity "$agent" agent "vbrl agent $agent"; done
rm -f "$dir/ca.srl"
if $add_agents; then
  echo "security: agent identities ${agents[*]} in $dir; run an agent with VBRL_SECURITY=$dir:AGENT"
else
  echo "security: CA, governance and ${roles[*]} ${agents[*]} identities in $dir; run a binary with VBRL_SECURITY=$dir:ROLE"
fi
