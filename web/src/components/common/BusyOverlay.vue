<script setup lang="ts">
import { state } from "../../stores/experiment";
import QueueStatus from "./QueueStatus.vue";
</script>

<template>
  <div v-if="state.busy" class="busy" role="status" aria-live="polite" data-testid="busy">
    <div class="spinner" />
    <span>{{ $t("app.busy") }}</span>
    <QueueStatus />
  </div>
</template>
