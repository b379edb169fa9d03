Content-Length: 83

{"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}}Content-Length: 99999999999

{}Content-Length: 5

[1,2]Content-Length: 47

{"jsonrpc": "2.0", "id": "x", "method": "nope"}