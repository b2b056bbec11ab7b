<script setup lang="ts">
import WalkSlot from "../components/common/WalkSlot.vue";
import { state } from "../stores/experiment";
</script>

<template>
  <section class="step" v-if="state.result">
    <WalkSlot :result="state.result" :design="state.doc" mode="walk" />
  </section>
</template>
