{"schema":"autocop/options@1",
"provenance":{"autocop":"0.1.0","command":"mine","inputs":[{"file":"trace.jsonl","sha256":"bc1aa4ec432a0fb4546690b4326c6e05a2427e232d79608e098d6e32fba69273"}],"parameters":{"mining":{"max_len":10,"min_len":2,"min_count":1,"gamma":0.6}},"seed":null},
"sim":{"sim":"driving","params":{}},
"goal_states":[[1]],
"mining":{"max_len":10,"min_len":2,"min_count":1,"gamma":0.6},
"states":[
]}
