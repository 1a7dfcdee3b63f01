// old_mission_client: asks qserver for a mission as a client of the protocol before
// MissionRequest.reply_partition (old_vbrl.idl), on plain Cyclone DDS with the loopback
// configuration, and reads vbrl/mission in the default partition.
//   old_mission_client DOMAIN CONFIG_XML_FILE AGENT_ID TIMEOUT_S
// Asks for episode 1 every 200 ms. Exit 0 and "mission episode=E stage=S d=D" on the first
// mission for AGENT_ID; exit 1 and "no mission" after TIMEOUT_S; exit 2 on a DDS error.
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "old_vbrl.h"

static char* read_all(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* text = calloc((size_t)n + 1, 1);
  if (text && fread(text, 1, (size_t)n, f) != (size_t)n) text[0] = '\0';
  fclose(f);
  return text;
}

static int fail(const char* what, dds_return_t rc) {
  fprintf(stderr, "old_mission_client: %s: %s\n", what, dds_strretcode(rc));
  return 2;
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: old_mission_client DOMAIN CONFIG_XML_FILE AGENT_ID TIMEOUT_S\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  char* config = read_all(argv[2]);
  if (!config) return fprintf(stderr, "old_mission_client: cannot read %s\n", argv[2]), 2;
  const dds_entity_t d = dds_create_domain(domain, config);
  if (d < 0) return fail("dds_create_domain", d);
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("dds_create_participant", participant);
  dds_qos_t* qos = dds_create_qos();  // topics.h's control_loop_qos: reliable, keep-last 8
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 8);
  const dds_entity_t request_topic = dds_create_topic(participant, &vbrl_msg_MissionRequest_desc, "vbrl/mission_request", NULL, NULL);
  const dds_entity_t mission_topic = dds_create_topic(participant, &vbrl_msg_Mission_desc, "vbrl/mission", NULL, NULL);
  if (request_topic < 0 || mission_topic < 0) return fail("dds_create_topic", request_topic < 0 ? request_topic : mission_topic);
  const dds_entity_t writer = dds_create_writer(participant, request_topic, qos, NULL);
  const dds_entity_t reader = dds_create_reader(participant, mission_topic, qos, NULL);
  if (writer < 0 || reader < 0) return fail("dds_create_writer/reader", writer < 0 ? writer : reader);

  vbrl_msg_MissionRequest request;
  memset(&request, 0, sizeof request);
  snprintf(request.agent_id, sizeof request.agent_id, "%s", argv[3]);
  request.episode = 1;
  const int tries = (int)(atof(argv[4]) * 5.0);
  for (int i = 0; i < tries; ++i) {
    const dds_return_t rc = dds_write(writer, &request);
    if (rc != DDS_RETCODE_OK) return fail("dds_write", rc);
    dds_sleepfor(DDS_MSECS(200));
    void* samples[8] = {NULL};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
    for (int k = 0; k < n; ++k) {
      const vbrl_msg_Mission* m = samples[k];
      if (infos[k].valid_data && strcmp(m->agent_id, request.agent_id) == 0) {
        printf("mission episode=%u stage=%u d=%g\n", m->episode, m->stage, m->difficulty);
        dds_delete(participant);
        return 0;
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
  }
  dds_publication_matched_status_t pm;
  dds_subscription_matched_status_t sm;
  dds_get_publication_matched_status(writer, &pm);
  dds_get_subscription_matched_status(reader, &sm);
  printf("no mission (request writer matched %u readers, mission reader matched %u writers)\n", pm.current_count, sm.current_count);
  dds_delete(participant);
  return 1;
}
